// asl-studio: the desktop application of Active SLAM Studio.
//
//   asl-studio [world.json]                       edit a world (default: the bundled simple world)
//   asl-studio --screenshots DIR [--world FILE]   write screenshots offscreen and exit
#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QTemporaryDir>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <utility>
#include <vector>

#include <unistd.h>

#include "app/gui/about.h"
#ifdef ASL_GUI_LIVE
#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>

#include "app/gui/live_controller.h"
#include "app/gui/plots/plot_widget.h"
#include "app/gui/train_controller.h"
#endif
#include "app/gui/main_window.h"
#include "app/gui/screenshots.h"
#include "app/gui/world_document.h"
#include "common/error.h"

namespace {

// Screenshots, --help and --version need no display: pick the offscreen platform before Qt
// starts, unless the caller chose one.
void UseOffscreenForScreenshots(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    if (std::strcmp(arg, "--screenshots") == 0 || std::strncmp(arg, "--bench-", 8) == 0 ||
        std::strncmp(arg, "--screenshots=", 14) == 0 || std::strcmp(arg, "--help") == 0 ||
        std::strcmp(arg, "-h") == 0 || std::strcmp(arg, "--version") == 0 ||
        std::strcmp(arg, "-v") == 0) {
      if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
      return;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  // libtorch's OpenMP runtime (libgomp) reads OMP_WAIT_POLICY once, when it is loaded, before
  // main. Its default lets idle OpenMP threads spin, and in this process (GUI thread, trainer,
  // env workers on 2 cores) the spinning starved the others: training from the GUI ran at 500
  // env steps/s against 770 with the passive policy, and the plots got new data on 8 against
  // 13.5 timer ticks per second (docs/BENCHMARKS.md, GUI). So unless the user chose a policy,
  // asl-studio restarts itself once with the passive one (if the restart fails, it goes on).
  if (std::getenv("OMP_WAIT_POLICY") == nullptr) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);
  }
  UseOffscreenForScreenshots(argc, argv);
  QApplication application(argc, argv);
  QApplication::setApplicationName("Active SLAM Studio");
  QApplication::setOrganizationName("Active SLAM Studio");
  QApplication::setApplicationVersion(asl::app::ApplicationVersion());

  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Active SLAM Studio: world editor, training and Active SLAM for a simulated Turtlebot2.");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshots_option(
      "screenshots", "Write screenshots of the main window and each panel into <dir>, then exit.",
      "dir");
  const QCommandLineOption world_option(
      "world", "World shown in the screenshots (default: the bundled complex world).", "file",
      QStringLiteral(ASL_ASSETS_DIR "/worlds/complex.json"));
  const QCommandLineOption bench_option(
      "bench-responsiveness",
      "Train <steps> env steps on the bundled simple world (offscreen) while a 5 ms timer probes "
      "the event loop; print the longest stall and the plot update rate, then exit.",
      "steps");
  parser.addOption(bench_option);
  parser.addOption(screenshots_option);
  parser.addOption(world_option);
  parser.addPositionalArgument("world", "World file to open.", "[world.json]");
  parser.process(application);

#ifdef ASL_GUI_LIVE
  if (parser.isSet(bench_option)) {
    QTemporaryDir folder;
    asl::app::MainWindow window(
        {.settings_path = folder.filePath("settings.ini"), .restore_layout = false});
    window.document()->Load(QStringLiteral(ASL_ASSETS_DIR "/worlds/simple.json"));
    asl::app::TrainOptions options;
    // what Run ▸ Train trains with fresh settings (8 envs, rollout 128, the default RPPO), for
    // <steps> env steps
    options.trainer.total_steps = parser.value(bench_option).toLongLong();
    auto* train = new asl::app::TrainController(&window, options);
    window.resize(1280, 800);
    window.show();
    QElapsedTimer clock;
    qint64 last_tick_ms = 0;
    qint64 longest_stall_ms = 0;
    QTimer probe;
    probe.setInterval(5);
    QObject::connect(&probe, &QTimer::timeout, [&] {
      const qint64 now = clock.elapsed();
      longest_stall_ms = std::max(longest_stall_ms, now - last_tick_ms - 5);
      last_tick_ms = now;
    });
    bool finished = false;
    QObject::connect(train, &asl::app::TrainController::TrainingFinished, [&] { finished = true; });
    if (!train->StartTraining(folder.filePath("run"))) return 1;
    // real repaints (paintEvent), counted from the first update on: before it the network is
    // being built and no plot has anything to show
    const asl::app::PlotWidget* plots[] = {train->return_plot(), train->reward_plot(),
                                           train->loss_plot(), train->live_plot()};
    clock.start();
    probe.start();
    qint64 first_data_ms = -1;
    int paints_at_first_data[4] = {0, 0, 0, 0};
    // the gaps between ticks that brought new data, each with the update in progress
    int seen_data_ticks = 0;
    qint64 last_data_ms = -1;
    std::vector<std::pair<qint64, size_t>> gaps_ms;
    while (!finished) {
      QApplication::processEvents(QEventLoop::WaitForMoreEvents, 100);
      if (first_data_ms < 0 && !train->live_plot()->series().at(0).points.empty()) {
        first_data_ms = clock.elapsed();
        for (int i = 0; i < 4; ++i) paints_at_first_data[i] = plots[i]->paint_count();
      }
      if (train->data_ticks() != seen_data_ticks) {
        seen_data_ticks = train->data_ticks();
        const qint64 now = clock.elapsed();
        if (last_data_ms >= 0) {
          gaps_ms.emplace_back(now - last_data_ms,
                               train->loss_plot()->series().at(0).points.size());
        }
        last_data_ms = now;
      }
    }
    std::sort(gaps_ms.begin(), gaps_ms.end(), std::greater<>());
    const auto count_over = [&](qint64 limit_ms) {
      return std::count_if(gaps_ms.begin(), gaps_ms.end(),
                           [&](const auto& gap) { return gap.first > limit_ms; });
    };
    std::printf("{\"gaps_over_100ms\": %ld, \"gaps_over_200ms\": %ld, \"longest_gaps_ms\": [",
                static_cast<long>(count_over(100)), static_cast<long>(count_over(200)));
    for (size_t i = 0; i < std::min<size_t>(5, gaps_ms.size()); ++i) {
      std::printf("%s[%lld, %zu]", i ? ", " : "", static_cast<long long>(gaps_ms[i].first),
                  gaps_ms[i].second);
    }
    std::printf("]}\n");
    const double seconds = clock.elapsed() / 1000.0;
    const double data_seconds = first_data_ms < 0 ? 0.0 : seconds - first_data_ms / 1000.0;
    const auto rate = [&](int i) {
      return data_seconds > 0 ? (plots[i]->paint_count() - paints_at_first_data[i]) / data_seconds
                              : 0.0;
    };
    // env 0's steps arrive in bursts (collection) between the learner's updates: the live
    // plot can repaint at most once per 33 ms tick that brought steps, so the data's own rate
    // bounds the repaint rate
    const std::vector<QPointF>& live_points = train->live_plot()->series().at(0).points;
    const double env0_steps = live_points.empty() ? 0.0 : live_points.back().x();
    double paint_seconds = 0.0;
    int paints = 0;
    for (const asl::app::PlotWidget* plot : plots) {
      paint_seconds += plot->paint_seconds();
      paints += plot->paint_count();
    }
    std::printf(
        "{\"data_ticks_per_s\": %.1f, \"longest_data_gap_ms\": %lld, \"live_data_ticks\": %d, "
        "\"live_plot_paints\": %d, \"mean_paint_ms\": %.3f, "
        "\"gui_thread_painting_fraction\": %.4f,\n",
        data_seconds > 0 ? train->data_ticks() / data_seconds : 0.0,
        static_cast<long long>(train->longest_data_gap_ms()), train->live_data_ticks(),
        train->live_plot()->paint_count(), paints > 0 ? 1000.0 * paint_seconds / paints : 0.0,
        paint_seconds / seconds);
    std::printf(
        " \"train_seconds\": %.2f, \"seconds_with_data\": %.2f, \"longest_stall_ms\": %lld, "
        "\"return_plot_paints_per_s\": %.1f, \"reward_plot_paints_per_s\": %.1f, "
        "\"loss_plot_paints_per_s\": %.1f, \"live_plot_paints_per_s\": %.1f, "
        "\"env0_steps_per_s\": %.1f, \"updates\": %zu, \"episodes\": %zu}\n",
        seconds, data_seconds, static_cast<long long>(longest_stall_ms), rate(0), rate(1), rate(2),
        rate(3), data_seconds > 0 ? env0_steps / data_seconds : 0.0,
        train->loss_plot()->series().at(0).points.size(),
        train->return_plot()->series().at(0).points.size());
    return 0;
  }
#endif
  if (parser.isSet(screenshots_option)) {
    // a fresh settings file: screenshots show the default layout, not the user's
    QTemporaryDir settings_dir;
    asl::app::MainWindow window(
        {.settings_path = settings_dir.filePath("settings.ini"), .restore_layout = false});
    try {
      asl::app::WorldDocument* document = window.document();
      document->Load(parser.value(world_option));
      asl::app::SelectShowcaseItem(window);
#ifdef ASL_GUI_LIVE
      // the live panels with content: 5 simulated seconds of teleop (a gentle left curve), in
      // real time so that the session stops where the panels show it (as fast as possible,
      // it would run on for many seconds before the stop took effect)
      asl::app::LiveOptions live_options;
      live_options.real_time = true;
      new asl::app::TrainController(&window);
      auto* live = new asl::app::LiveController(&window, live_options);
      if (live->StartSession(QString())) {
        live->SetTeleopCommand(0.25, 0.35);
        QElapsedTimer waited;
        waited.start();
        while ((live->latest_frame() == nullptr || live->latest_frame()->time_s < 5.0) &&
               waited.elapsed() < 120000) {
          QApplication::processEvents(QEventLoop::AllEvents, 50);
        }
        live->StopSession();
      }
#endif
      for (const QString& file :
           asl::app::WriteScreenshots(window, parser.value(screenshots_option))) {
        std::printf("%s\n", file.toLocal8Bit().constData());
      }
    } catch (const std::exception& error) {
      std::fprintf(stderr, "asl-studio: %s\n", error.what());
      return 1;
    }
    return 0;
  }

  asl::app::MainWindow window;
#ifdef ASL_GUI_LIVE
  auto* live = new asl::app::LiveController(&window);  // children of the window
  auto* train = new asl::app::TrainController(&window);
  asl::app::ConnectTrainingToLive(train, live);
#endif
  window.show();
  const QStringList files = parser.positionalArguments();
  if (!files.isEmpty()) {
    window.OpenWorld(files.front());
  } else if (const QString bundled = QStringLiteral(ASL_ASSETS_DIR "/worlds/simple.json");
             QFileInfo::exists(bundled)) {
    window.OpenWorld(bundled);
  }
  return QApplication::exec();
}
