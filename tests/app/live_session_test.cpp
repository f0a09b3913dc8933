// The live parts driven through the main window: a teleop Active SLAM session on its worker
// thread feeds the map, camera and velocity panels; Export writes map files that load back;
// pause, stop, closing the window and a bad checkpoint.
#include <QAction>
#include <QApplication>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QSet>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/gui/camera_panel.h"
#include "app/gui/live_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/map_panel.h"
#include "app/gui/plots/plot_widget.h"
#include "app/gui/view3d_panel.h"
#include "app/gui/world_view.h"
#include "mapping/map_io.h"
#include "rl/checkpoint.h"

#include "test_support.h"

namespace asl::app {

using testing::FakePrompts;
using testing::WorldPath;

class LiveSessionTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void teleopFeedsPanelsAndExportedMapLoadsBack();
  void arrowKeysDriveTheRobot();
  void pauseHoldsSimulatedTime();
  void closingTheWindowStopsAndJoinsTheWorker();
  void badCheckpointShowsErrorAndStartsNothing();
  void frontierGuidanceFollowsTheRunMenu();
  void movingAverageFollowsTheRunMenu();

 private:
  /// Processes events until the newest frame reached `time_s` of simulated time.
  bool WaitForSimTime(double time_s);
  /// Processes events until the newest frame is the worker's pause frame and is drawn.
  bool WaitForPauseAcknowledged();
  /// Exports the map into `name` (a folder in the test's temporary folder) and returns the
  /// metrics.json written (null on failure).
  nlohmann::json ExportMetrics(const QString& name);

  std::unique_ptr<QTemporaryDir> folder_;
  FakePrompts::Record record_;
  UserPrompts::SaveChoice save_choice_ = UserPrompts::SaveChoice::kDiscard;
  QString open_path_;
  QString save_path_;
  QStringList live_errors_;
  std::unique_ptr<MainWindow> window_;
  LiveController* live_ = nullptr;
};

void LiveSessionTest::init() {
  folder_ = std::make_unique<QTemporaryDir>();
  record_ = {};
  live_errors_.clear();
  window_ = std::make_unique<MainWindow>(
      MainWindowOptions{.settings_path = folder_->filePath("settings.ini"),
                        .restore_layout = false},
      std::make_unique<FakePrompts>(&record_, &save_choice_, &open_path_, &save_path_));
  LiveOptions options;
  options.real_time = false;  // as fast as possible: the test takes seconds
  // unthrottled, a loaded machine can simulate the default 300 s before the test has looked at
  // a frame; a session that ended then would not advance after a resume
  options.session.max_time_s = 1e6;
  LivePrompts prompts;
  prompts.show_error = [this](QWidget*, const QString& title, const QString& message) {
    live_errors_ << title + ": " + message;
  };
  live_ = new LiveController(window_.get(), options, prompts);
  window_->resize(1200, 800);
  window_->show();
  QVERIFY(window_->OpenWorld(WorldPath("simple")));
}

void LiveSessionTest::cleanup() {
  window_.reset();  // the controller (a child) stops and joins its worker
  live_ = nullptr;
}

bool LiveSessionTest::WaitForSimTime(double time_s) {
  QElapsedTimer waited;
  waited.start();
  while (waited.elapsed() < 90000) {
    if (live_->latest_frame() != nullptr && live_->latest_frame()->time_s >= time_s) return true;
    QTest::qWait(20);
  }
  return false;
}

bool LiveSessionTest::WaitForPauseAcknowledged() {
  QElapsedTimer waited;
  waited.start();
  while (waited.elapsed() < 90000) {
    if (live_->latest_frame() != nullptr && live_->latest_frame()->paused &&
        live_->latest_drawn()) {
      return true;
    }
    QTest::qWait(20);
  }
  return false;
}

nlohmann::json LiveSessionTest::ExportMetrics(const QString& name) {
  const QString out = folder_->filePath(name);
  QSignalSpy exported(live_, &LiveController::ExportFinished);
  live_->ExportMap(out);
  if (!exported.wait(60000) || !exported.at(0).at(1).toString().isEmpty()) return nullptr;
  std::ifstream in(std::filesystem::path(out.toStdString()) / "metrics.json");
  return nlohmann::json::parse(in, nullptr, false);
}

void LiveSessionTest::teleopFeedsPanelsAndExportedMapLoadsBack() {
  QVERIFY(live_->StartSession(QString()));
  QVERIFY(live_->running());
  live_->SetTeleopCommand(0.2, 0.3);
  QVERIFY(WaitForSimTime(5.0));
  live_->SetPaused(true);
  // a step in flight when Pause is asked for finishes first; the worker then publishes a frame
  // marked paused and takes no step after it: wait for that frame and for the timer to draw it
  QVERIFY(WaitForPauseAcknowledged());
  const std::shared_ptr<const ActiveSlamFrame> frame = live_->latest_frame();
  QVERIFY(frame != nullptr);
  QVERIFY(frame->time_s >= 5.0);
  QVERIFY(live_->drawn_frames() >= 2);

  // the map panel shows the SLAM map with its trajectory and particles
  const mapping::MapSnapshot& map = live_->map_panel()->map();
  QCOMPARE(map.width, frame->map.width);
  QCOMPARE(map.height, frame->map.height);
  int known = 0;
  for (float p : map.occupancy) known += p >= 0.0f ? 1 : 0;
  QVERIFY2(known > 2000, qPrintable(QString("only %1 known cells").arg(known)));
  QVERIFY(map.trajectory.size() >= 5);
  QVERIFY(!map.particle_poses.empty());
  QCOMPARE(live_->map_panel()->map_image().width(), map.width);
  // the robot moved along a left curve: the true trajectory has one pose per step
  QCOMPARE(static_cast<int>(frame->true_trajectory.size()), frame->step_count);
  const sim::Pose2 start = frame->true_trajectory.front();
  const sim::Pose2 end = frame->true_trajectory.back();
  QVERIFY(std::hypot(end.x - start.x, end.y - start.y) > 0.3);

  // the camera panel shows the camera image at the env's resolution, and the scan
  const ActiveSlamOptions defaults;
  QCOMPARE(live_->camera_panel()->rgb_image().width(), defaults.env.camera.width);
  QCOMPARE(live_->camera_panel()->rgb_image().height(), defaults.env.camera.height);
  QVERIFY(!live_->camera_panel()->scan().ranges_m.empty());

  // the 3D view shows the rasterized world at the viewer's resolution, not a blank image
  const QImage& view = live_->view3d_panel()->image();
  QCOMPARE(view.width(), ActiveSlamWorkerOptions{}.viewer.width);
  QSet<QRgb> colours;
  for (int y = 0; y < view.height(); y += 8) {
    for (int x = 0; x < view.width(); x += 8) colours.insert(view.pixel(x, y));
  }
  // floor, sky, walls, the robot's parts: several flat-shaded colours, not a blank image
  QVERIFY2(colours.size() >= 5, qPrintable(QString("%1 colours").arg(colours.size())));
  // dragging orbits the view: the next frame is drawn from elsewhere
  const sim::OrbitView before = live_->view3d_panel()->view().orbit;
  QTest::mousePress(live_->view3d_panel(), Qt::LeftButton, {}, QPoint(100, 100));
  QMouseEvent move(QEvent::MouseMove, QPointF(160, 120),
                   live_->view3d_panel()->mapToGlobal(QPointF(160, 120)), Qt::NoButton,
                   Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(live_->view3d_panel(), &move);
  QVERIFY(std::abs(live_->view3d_panel()->view().orbit.azimuth_rad - before.azimuth_rad) > 0.3);

  // the velocity plots have one point per step, at the commanded (v, ω)
  const std::vector<QPointF>& v = live_->linear_velocity_plot()->series().at(0).points;
  const std::vector<QPointF>& w = live_->angular_velocity_plot()->series().at(0).points;
  QCOMPARE(static_cast<int>(v.size()), frame->step_count);
  QCOMPARE(static_cast<int>(w.size()), frame->step_count);
  QVERIFY(std::abs(v.back().x() - frame->time_s) < 1e-9);
  QVERIFY(std::abs(v.back().y() - 0.2) < 1e-6);
  QVERIFY(std::abs(w.back().y() - 0.3) < 1e-6);

  // Export writes map files that load back as the map the panel shows
  const QString out = folder_->filePath("export");
  QSignalSpy exported(live_, &LiveController::ExportFinished);
  live_->ExportMap(out);
  QVERIFY(exported.wait(30000));
  QCOMPARE(exported.at(0).at(1).toString(), QString());
  const mapping::TrinaryMap loaded =
      mapping::ReadPgmYaml(std::filesystem::path(out.toStdString()) / "map.yaml");
  const mapping::TrinaryMap shown = mapping::ToTrinaryMap(live_->latest_frame()->map);
  QCOMPARE(loaded.width, shown.width);
  QCOMPARE(loaded.height, shown.height);
  QVERIFY(std::abs(loaded.resolution_m - shown.resolution_m) < 1e-9);
  int same = 0;
  for (size_t i = 0; i < shown.cells.size(); ++i) same += loaded.cells[i] == shown.cells[i];
  QVERIFY2(same >= 0.99 * shown.cells.size(),
           qPrintable(QString("%1 of %2 cells agree").arg(same).arg(shown.cells.size())));
  QVERIFY(std::filesystem::exists(std::filesystem::path(out.toStdString()) / "map.png"));

  // the plots export as PNG and CSV: a header and one row per point
  const QString plots = folder_->filePath("plots");
  live_->ExportPlots(plots);
  QVERIFY(QImage(plots + "/velocity_linear.png").width() > 0);
  std::ifstream csv((plots + "/velocity_angular.csv").toStdString());
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  QCOMPARE(rows, 1 + frame->step_count);

  live_->StopSession();
  QVERIFY(!live_->running());
  QVERIFY(live_errors_.isEmpty());
}

void LiveSessionTest::arrowKeysDriveTheRobot() {
  // frames queued before a key event still carry the old command: wait for the plots to show
  // the new one instead of for some simulated time
  const double speed = LiveOptions{}.teleop_speed_mps, turn = LiveOptions{}.teleop_turn_radps;
  QVERIFY(live_->StartSession(QString()));
  window_->view()->setFocus();
  const std::vector<QPointF>& v = live_->linear_velocity_plot()->series().at(0).points;
  const std::vector<QPointF>& w = live_->angular_velocity_plot()->series().at(0).points;
  const auto last_is = [](const std::vector<QPointF>& points, double value) {
    return !points.empty() && std::abs(points.back().y() - value) < 1e-6;
  };
  QTest::keyPress(window_->view(), Qt::Key_Up);
  QTRY_VERIFY_WITH_TIMEOUT(last_is(v, speed) && last_is(w, 0.0), 60000);
  QTest::keyRelease(window_->view(), Qt::Key_Up);
  QTest::keyPress(window_->view(), Qt::Key_Left);
  // no key for ↑: the robot turns in place (v = 0 applied, not the policy range's 0.1 m/s)
  QTRY_VERIFY_WITH_TIMEOUT(last_is(w, turn) && last_is(v, 0.0), 60000);
  QTest::keyRelease(window_->view(), Qt::Key_Left);

  // no key at all: (0, 0), and after the 1 m/s² / 3 rad/s² ramps the robot stands still
  QTRY_VERIFY_WITH_TIMEOUT(last_is(w, 0.0) && last_is(v, 0.0), 60000);
  QVERIFY(WaitForSimTime(live_->latest_frame()->time_s + 1.0));
  const sim::Pose2 still = live_->latest_frame()->X_WR;
  QVERIFY(WaitForSimTime(live_->latest_frame()->time_s + 1.0));
  const sim::Pose2 later = live_->latest_frame()->X_WR;
  QVERIFY2(std::hypot(later.x - still.x, later.y - still.y) < 1e-3,
           qPrintable(QString::number(std::hypot(later.x - still.x, later.y - still.y))));
  QVERIFY(std::abs(std::remainder(later.theta - still.theta, 2 * M_PI)) < 1e-3);

  // ↓: the worker applies v = -speed (the robot backs up; how far it gets depends on what is
  // behind it after this free drive: app_core_test checks the motion from a known pose)
  QTest::keyPress(window_->view(), Qt::Key_Down);
  QTRY_VERIFY_WITH_TIMEOUT(last_is(v, -speed), 60000);
  QTest::keyRelease(window_->view(), Qt::Key_Down);
  // the editor did not receive the arrow keys (nothing was nudged or edited)
  QVERIFY(!window_->isWindowModified());
}

void LiveSessionTest::pauseHoldsSimulatedTime() {
  // the contract: once the worker acknowledged the pause (its frame marked paused), simulated
  // time does not advance at all (no tolerance) until Resume; a step in flight when Pause was
  // asked for may still finish before the acknowledgement
  QVERIFY(live_->StartSession(QString()));
  QVERIFY(WaitForSimTime(1.0));
  live_->SetPaused(true);
  QVERIFY(WaitForPauseAcknowledged());
  const std::shared_ptr<const ActiveSlamFrame> paused = live_->latest_frame();
  const size_t plotted = live_->linear_velocity_plot()->series().at(0).points.size();
  QCOMPARE(static_cast<int>(plotted), paused->step_count);
  // exports are served by the worker loop while it holds: each one is a round trip through it,
  // and the session it writes has exactly the paused frame's steps and time
  for (const QString& name : {QStringLiteral("paused_1"), QStringLiteral("paused_2")}) {
    QTest::qWait(250);
    const nlohmann::json metrics = ExportMetrics(name);
    QVERIFY2(metrics.is_object(), qPrintable(name));
    QCOMPARE(metrics.at("steps").get<int>(), paused->step_count);
    QCOMPARE(metrics.at("simulated_s").get<double>(), paused->time_s);
  }
  QVERIFY(live_->latest_frame() == paused);  // no frame after the pause frame
  QCOMPARE(live_->linear_velocity_plot()->series().at(0).points.size(), plotted);
  live_->SetPaused(false);
  QVERIFY(WaitForSimTime(paused->time_s + 1.0));
  QVERIFY(!live_->latest_frame()->paused);
}

void LiveSessionTest::closingTheWindowStopsAndJoinsTheWorker() {
  QVERIFY(live_->StartSession(QString()));
  QVERIFY(WaitForSimTime(0.5));
  QVERIFY(window_->close());
  QVERIFY(!live_->running());
}

void LiveSessionTest::badCheckpointShowsErrorAndStartsNothing() {
  const QString bad = folder_->filePath("missing.pt");
  QVERIFY(!live_->StartSession(bad));
  QVERIFY(!live_->running());
  QCOMPARE(live_errors_.size(), 1);
  QVERIFY2(live_errors_.front().contains("missing.pt"), qPrintable(live_errors_.front()));
}

// The shipped policy drives with the frontier guidance by default, and the frames carry its
// waypoint for the map panel; with Run ▸ Frontier guidance unchecked the policy drives alone.
void LiveSessionTest::frontierGuidanceFollowsTheRunMenu() {
  const QString policy = QString::fromStdString(
      (std::filesystem::path(ASL_SOURCE_DIR) / "assets/policies/rppo_simple_to_complex.ckpt")
          .string());
  auto* guidance = window_->findChild<QAction*>("action_frontier_guidance");
  QVERIFY(guidance != nullptr);
  QVERIFY(guidance->isChecked());
  for (const bool guided : {true, false}) {
    guidance->setChecked(guided);
    QVERIFY(live_->StartSession(policy));
    QVERIFY(WaitForSimTime(3.0));
    const auto frame = live_->latest_frame();
    QCOMPARE(frame->frontier.found, guided);
    if (guided) {
      // the waypoint lies within the lookahead (plus a cell) of the robot's estimate
      const mapping::Pose2 robot = frame->map.trajectory.back();
      const double distance = std::hypot(frame->frontier.waypoint_m.x() - robot.x,
                                         frame->frontier.waypoint_m.y() - robot.y);
      QVERIFY2(distance <= FrontierGuidanceOptions{}.frontier.lookahead_m + 0.5,
               qPrintable(QString("waypoint %1 m away").arg(distance)));
    }
    const nlohmann::json metrics = ExportMetrics(guided ? "guided" : "alone");
    QCOMPARE(QString::fromStdString(metrics.value("guidance", std::string())),
             guided ? QString("frontier") : QString("none"));
    live_->StopSession();
  }
  QVERIFY(live_errors_.isEmpty());
}

// A policy whose file keeps a moving average of its weights enables Run ▸ Moving average of the
// weights, and checked, the session drives with the average. The test's average is the shipped
// policy with its actor's output layer set to give the mean action (-0.5, 0.5) whatever it sees
// (inside the action bounds, where a trained policy does not stay): v = 0.3 - 0.2 / 2 = 0.2 m/s,
// omega = (pi/3) / 2 rad/s at every step; the trained weights drive otherwise.
void LiveSessionTest::movingAverageFollowsTheRunMenu() {
  const std::filesystem::path shipped =
      std::filesystem::path(ASL_SOURCE_DIR) / "assets/policies/rppo_simple_to_complex.ckpt";
  rl::Checkpoint checkpoint = rl::LoadCheckpoint(shipped);
  std::vector<rl::NamedTensor> average;
  int output_layer_tensors = 0;
  for (const rl::NamedTensor& t : checkpoint.tensors) {
    if (t.name.rfind("net.", 0) != 0) continue;
    rl::NamedTensor& a = average.emplace_back(t);
    a.name = rl::kAverageTensorPrefix + t.name;
    // the actor's output layer is its only one with two outputs
    if (t.name.rfind("net.actor.", 0) == 0 && !t.shape.empty() && t.shape[0] == 2) {
      ++output_layer_tensors;
      if (t.shape.size() == 1) {
        a.values = {-0.5f, 0.5f};
      } else {
        std::fill(a.values.begin(), a.values.end(), 0.0f);
      }
    }
  }
  QCOMPARE(output_layer_tensors, 2);
  checkpoint.tensors.insert(checkpoint.tensors.end(), average.begin(), average.end());
  const QString averaged_file = folder_->filePath("averaged.ckpt");
  rl::SaveCheckpoint(averaged_file.toStdString(), checkpoint);

  auto* average_action = window_->findChild<QAction*>("action_policy_average");
  QVERIFY(average_action != nullptr);
  QVERIFY(!average_action->isEnabled());  // the shipped policy keeps none
  QVERIFY(live_->SetPolicy(averaged_file));
  QVERIFY(live_->policy_has_average());
  QVERIFY(average_action->isEnabled());
  window_->findChild<QAction*>("action_frontier_guidance")->setChecked(false);
  auto* label = window_->findChild<QLabel*>("policy_label");
  QVERIFY(label != nullptr);
  for (const bool averaged : {true, false}) {
    average_action->setChecked(averaged);
    QCOMPARE(label->text().contains("(moving average)"), averaged);
    QVERIFY(live_->StartSession(live_->policy_path()));
    QVERIFY(WaitForSimTime(3.0));
    const QString name = averaged ? "averaged" : "trained";
    const nlohmann::json metrics = ExportMetrics(name);
    QCOMPARE(QString::fromStdString(metrics.value("weights", std::string())),
             averaged ? QString("moving average") : QString("trained"));
    live_->StopSession();
    // velocities.csv: time_s,v_mps,omega_radps,...; printed to 6 significant digits
    std::ifstream csv(std::filesystem::path(folder_->filePath(name).toStdString()) /
                      "velocities.csv");
    std::string line;
    std::getline(csv, line);
    int steps = 0, on_the_arc = 0;
    while (std::getline(csv, line)) {
      double time_s = 0.0, v = 0.0, omega = 0.0;
      QCOMPARE(std::sscanf(line.c_str(), "%lf,%lf,%lf", &time_s, &v, &omega), 3);
      ++steps;
      if (std::abs(v - 0.2) < 1e-4 && std::abs(omega - std::numbers::pi / 6) < 1e-4) ++on_the_arc;
    }
    QVERIFY2(steps >= 15, qPrintable(QString("%1 steps").arg(steps)));
    if (averaged) {
      QCOMPARE(on_the_arc, steps);
    } else {
      QVERIFY2(on_the_arc < steps / 2, qPrintable(QString("%1 of %2").arg(on_the_arc).arg(steps)));
    }
  }
  // a policy without an average turns the choice off
  average_action->setChecked(true);
  QVERIFY(live_->SetPolicy(QString::fromStdString(shipped.string())));
  QVERIFY(!average_action->isEnabled());
  QVERIFY(!average_action->isChecked());
  QVERIFY(!label->text().contains("(moving average)"));
  QVERIFY(live_errors_.isEmpty());
}

}  // namespace asl::app

QTEST_MAIN(asl::app::LiveSessionTest)
#include "live_session_test.moc"
