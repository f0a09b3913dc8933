// asl-studio: the desktop application of Active SLAM Studio.
//
//   asl-studio [world.json]                       edit a world (default: the bundled simple world)
//   asl-studio --screenshots DIR [--world FILE]   write screenshots offscreen and exit
#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QTemporaryDir>
#include <cstdio>
#include <cstring>

#include "app/gui/about.h"
#ifdef ASL_GUI_LIVE
#include <QElapsedTimer>

#include "app/gui/live_controller.h"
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
    if (std::strcmp(arg, "--screenshots") == 0 || std::strncmp(arg, "--screenshots=", 14) == 0 ||
        std::strcmp(arg, "--help") == 0 || std::strcmp(arg, "-h") == 0 ||
        std::strcmp(arg, "--version") == 0 || std::strcmp(arg, "-v") == 0) {
      if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
      return;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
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
  parser.addOption(screenshots_option);
  parser.addOption(world_option);
  parser.addPositionalArgument("world", "World file to open.", "[world.json]");
  parser.process(application);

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
      // the live panels with content: 6 simulated seconds of teleop (a gentle left curve),
      // as fast as possible
      asl::app::LiveOptions live_options;
      live_options.real_time = false;
      new asl::app::TrainController(&window);
      auto* live = new asl::app::LiveController(&window, live_options);
      if (live->StartSession(QString())) {
        live->SetTeleopCommand(0.25, 0.35);
        QElapsedTimer waited;
        waited.start();
        while ((live->latest_frame() == nullptr || live->latest_frame()->time_s < 6.0) &&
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
  new asl::app::LiveController(&window);  // children of the window
  new asl::app::TrainController(&window);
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
