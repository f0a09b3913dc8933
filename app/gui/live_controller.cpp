#include "app/gui/live_controller.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QStatusBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

#include "app/gui/camera_panel.h"
#include "app/gui/main_window.h"
#include "app/gui/map_panel.h"
#include "app/gui/plots/plot_widget.h"
#include "app/gui/view3d_panel.h"
#include "app/gui/world_document.h"
#include "common/error.h"
#include "rl/exploration_run.h"
#include "rl/policy.h"
#include "sim/robot_model.h"

namespace asl::app {
namespace {

LivePrompts WithDefaults(LivePrompts prompts) {
  if (!prompts.ask_checkpoint) {
    prompts.ask_checkpoint = [](QWidget* parent) {
      return QFileDialog::getOpenFileName(parent, QStringLiteral("Policy checkpoint to run"),
                                          QString(),
                                          QStringLiteral("Checkpoints (*.ckpt);;All (*)"));
    };
  }
  if (!prompts.ask_export_folder) {
    prompts.ask_export_folder = [](QWidget* parent) {
      return QFileDialog::getExistingDirectory(parent, QStringLiteral("Export into folder"));
    };
  }
  if (!prompts.show_error) {
    prompts.show_error = [](QWidget* parent, const QString& title, const QString& message) {
      QMessageBox::warning(parent, title, message);
    };
  }
  return prompts;
}

}  // namespace

LiveController::LiveController(MainWindow* window, const LiveOptions& options, LivePrompts prompts)
    : QObject(window), window_(window), options_(options), prompts_(WithDefaults(prompts)) {
  CreatePanels();
  CreateActions();
  frame_timer_.setInterval(options_.frame_interval_ms);
  connect(&frame_timer_, &QTimer::timeout, this, &LiveController::DrawLatest);
  window_->installEventFilter(this);
  // the arrow keys reach whichever widget has focus: watch them application-wide
  qApp->installEventFilter(this);
  policy_label_ = new QLabel(QStringLiteral("policy: none"));
  policy_label_->setObjectName("policy_label");
  window_->statusBar()->addPermanentWidget(policy_label_);
  progress_ = new QProgressBar;
  progress_->setObjectName("session_progress");
  progress_->setMaximumWidth(260);
  progress_->setRange(0, 1000);
  progress_->setVisible(false);
  window_->statusBar()->addPermanentWidget(progress_);
  // the shipped policy, so that Run Active SLAM works at once
  if (const QString shipped = DefaultCheckpoint(); !shipped.isEmpty()) {
    // no dialog at start-up: a broken shipped file is reported in the status bar
    const QString error = LoadPolicy(shipped);
    if (!error.isEmpty()) {
      window_->statusBar()->showMessage(QStringLiteral("Shipped policy not loaded: %1").arg(error));
    }
  }
  UpdateActions();
}

LiveController::~LiveController() {
  qApp->removeEventFilter(this);
  // the window and the panels may already be gone (the controller is the window's child):
  // only stop and join the worker
  if (thread_.joinable()) {
    worker_->RequestStop();
    thread_.join();
  }
}

void LiveController::CreatePanels() {
  view3d_panel_ = new View3dPanel;
  view3d_panel_->setObjectName("view3d_panel");
  QDockWidget* view3d_dock = window_->AddPanel(QStringLiteral("view3d"), QStringLiteral("3D view"),
                                               view3d_panel_, Qt::RightDockWidgetArea);
  connect(view3d_panel_, &View3dPanel::ViewChanged, this, [this](const ViewerView& view) {
    if (worker_ != nullptr) worker_->SetView(view);
  });
  map_panel_ = new MapPanel;
  map_panel_->setObjectName("map_panel");
  QDockWidget* map_dock = window_->AddPanel(QStringLiteral("map"), QStringLiteral("Occupancy map"),
                                            map_panel_, Qt::RightDockWidgetArea);
  // the 3D view and the map share one tabbed dock (the right column is narrow)
  window_->tabifyDockWidget(view3d_dock, map_dock);
  view3d_dock->raise();
  camera_panel_ = new CameraPanel;
  camera_panel_->setObjectName("camera_panel");
  window_->AddPanel(QStringLiteral("camera"), QStringLiteral("Camera and lidar"), camera_panel_,
                    Qt::BottomDockWidgetArea);
  auto* velocity = new QWidget;
  auto* layout = new QVBoxLayout(velocity);
  layout->setContentsMargins(0, 0, 0, 0);
  linear_plot_ = new PlotWidget(QStringLiteral("Linear velocity"), QStringLiteral("time (s)"),
                                QStringLiteral("v (m/s)"));
  linear_plot_->AddSeries(QStringLiteral("v"), QColor(30, 110, 220));
  angular_plot_ = new PlotWidget(QStringLiteral("Angular velocity"), QStringLiteral("time (s)"),
                                 QStringLiteral("ω (rad/s)"));
  angular_plot_->AddSeries(QStringLiteral("omega"), QColor(220, 90, 30));
  layout->addWidget(linear_plot_);
  layout->addWidget(angular_plot_);
  window_->AddPanel(QStringLiteral("velocity"), QStringLiteral("Velocities"), velocity,
                    Qt::BottomDockWidgetArea);
}

void LiveController::CreateActions() {
  QMenu* menu = window_->ActionsMenu();
  run_action_ = menu->addAction(QStringLiteral("Run &Active SLAM…"));
  run_action_->setObjectName("action_run_active_slam");
  run_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  run_action_->setStatusTip(QStringLiteral("The policy drives the robot, the SLAM maps"));
  connect(run_action_, &QAction::triggered, this, [this] {
    if (policy_path_.isEmpty()) {
      const QString chosen = prompts_.ask_checkpoint(window_);
      if (chosen.isEmpty() || !SetPolicy(chosen)) return;
    }
    StartSession(policy_path_);
  });
  teleop_action_ = menu->addAction(QStringLiteral("&Teleop"));
  teleop_action_->setObjectName("action_teleop");
  teleop_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
  teleop_action_->setStatusTip(
      QStringLiteral("Drive the robot with the arrow keys; the SLAM maps"));
  connect(teleop_action_, &QAction::triggered, this, [this] { StartSession(QString()); });
  pause_action_ = menu->addAction(QStringLiteral("&Pause"));
  pause_action_->setObjectName("action_pause");
  pause_action_->setCheckable(true);
  pause_action_->setShortcut(QKeySequence(Qt::Key_F6));
  connect(pause_action_, &QAction::toggled, this, &LiveController::SetPaused);
  stop_action_ = menu->addAction(QStringLiteral("&Stop"));
  stop_action_->setObjectName("action_stop");
  stop_action_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
  connect(stop_action_, &QAction::triggered, this, &LiveController::StopSession);
  real_time_action_ = menu->addAction(QStringLiteral("Real &time"));
  real_time_action_->setObjectName("action_real_time");
  real_time_action_->setCheckable(true);
  real_time_action_->setChecked(options_.real_time);
  real_time_action_->setStatusTip(
      QStringLiteral("Simulate in real time (off: as fast as possible); applies to the next run"));
  frontier_action_ = menu->addAction(QStringLiteral("&Frontier guidance"));
  frontier_action_->setObjectName("action_frontier_guidance");
  frontier_action_->setCheckable(true);
  frontier_action_->setChecked(options_.session.guidance.enabled);
  frontier_action_->setStatusTip(
      QStringLiteral("A frontier planner on the SLAM map steers and a lidar shield vetoes unsafe "
                     "arcs (off: the policy alone, as in the paper); applies to the next run"));
  average_action_ = menu->addAction(QStringLiteral("Moving &average of the weights"));
  average_action_->setObjectName("action_policy_average");
  average_action_->setCheckable(true);
  average_action_->setEnabled(false);  // until a policy that keeps an average is loaded
  average_action_->setStatusTip(
      QStringLiteral("The policy drives with the moving average of its weights that its "
                     "training kept (asl train --ema-decay; as asl explore --ema); off: with its "
                     "trained weights. Only for a policy that keeps one; applies to the next run"));
  connect(average_action_, &QAction::toggled, this, [this] { ShowPolicy(); });
  menu->addSeparator();
  export_map_action_ = menu->addAction(QStringLiteral("Export &map…"));
  export_map_action_->setObjectName("action_export_map");
  export_map_action_->setStatusTip(
      QStringLiteral("map.pgm + map.yaml, map.png, trajectories, velocities and metrics"));
  connect(export_map_action_, &QAction::triggered, this, [this] {
    const QString folder = prompts_.ask_export_folder(window_);
    if (!folder.isEmpty()) ExportMap(folder);
  });
  export_plots_action_ = menu->addAction(QStringLiteral("Export &plots…"));
  export_plots_action_->setObjectName("action_export_plots");
  export_plots_action_->setStatusTip(QStringLiteral("The velocity plots as PNG and CSV"));
  connect(export_plots_action_, &QAction::triggered, this, [this] {
    const QString folder = prompts_.ask_export_folder(window_);
    if (folder.isEmpty()) return;
    try {
      ExportPlots(folder);
    } catch (const std::exception& error) {
      prompts_.show_error(window_, QStringLiteral("Export plots"), QString::fromUtf8(error.what()));
    }
  });
  load_checkpoint_action_ = new QAction(QStringLiteral("&Load checkpoint…"), this);
  load_checkpoint_action_->setObjectName("action_load_checkpoint");
  load_checkpoint_action_->setStatusTip(
      QStringLiteral("Choose the policy that Run Active SLAM drives with"));
  connect(load_checkpoint_action_, &QAction::triggered, this, [this] {
    const QString chosen = prompts_.ask_checkpoint(window_);
    if (!chosen.isEmpty()) SetPolicy(chosen);
  });
  window_->AddFileAction(load_checkpoint_action_);
  connect(this, &LiveController::ExportFinished, this,
          [this](const QString& folder, const QString& error) {
            if (!error.isEmpty()) {
              prompts_.show_error(window_, QStringLiteral("Export map"), error);
            } else {
              window_->statusBar()->showMessage(QStringLiteral("Map exported to %1").arg(folder),
                                                5000);
            }
          });
}

QString LiveController::DefaultCheckpoint() const {
  std::error_code error;
  const std::filesystem::path policies = sim::DefaultAssetsDir() / "policies";
  for (const auto& entry : std::filesystem::directory_iterator(policies, error)) {
    if (entry.path().extension() == ".ckpt") return QString::fromStdString(entry.path().string());
  }
  return {};
}

bool LiveController::SetPolicy(const QString& checkpoint) {
  const QString error = LoadPolicy(checkpoint);
  if (!error.isEmpty()) {
    prompts_.show_error(window_, QStringLiteral("Load checkpoint"), error);
    return false;
  }
  window_->statusBar()->showMessage(
      QStringLiteral("Run Active SLAM drives with %1").arg(checkpoint), 8000);
  return true;
}

QString LiveController::LoadPolicy(const QString& checkpoint) {
  QString env_text;
  bool has_average = false;
  try {
    // loaded once to check it (each session loads its own: a Policy is one thread's)
    const std::filesystem::path path = checkpoint.toStdString();
    const std::unique_ptr<rl::Policy> policy = rl::Policy::Load(path);
    rl::PolicyEnvSource source = rl::PolicyEnvSource::kCheckpoint;
    const rl::ExplorationEnvOptions env = rl::EnvOptionsForPolicy(*policy, path, &source);
    env_text = QString::fromStdString(rl::DescribePolicyEnv(source, env));
    has_average = policy->has_average();
  } catch (const std::exception& error) {
    QString message = QString::fromUtf8(error.what());
    if (!message.contains(checkpoint)) message = checkpoint + ": " + message;
    return message;
  }
  policy_path_ = checkpoint;
  policy_env_text_ = env_text;
  // a policy without an average drives with its trained weights: the choice cannot stand
  average_action_->setEnabled(has_average);
  if (!has_average) average_action_->setChecked(false);
  ShowPolicy();
  return {};
}

bool LiveController::policy_has_average() const {
  // the action is enabled exactly for a policy that keeps an average (LoadPolicy)
  return average_action_->isEnabled();
}

void LiveController::ShowPolicy() {
  const bool average = average_action_->isChecked();
  policy_label_->setText(QStringLiteral("policy: %1%2")
                             .arg(QFileInfo(policy_path_).fileName(),
                                  average ? QStringLiteral(" (moving average)") : QString()));
  // the env it drives in: a policy whose file records none runs in a guessed one
  policy_label_->setToolTip(QStringLiteral("%1\n%2 weights; runs in %3")
                                .arg(policy_path_,
                                     average ? QStringLiteral("the moving average of its")
                                             : QStringLiteral("its trained"),
                                     policy_env_text_));
}

bool LiveController::StartSession(const QString& checkpoint) {
  StopSession();
  std::unique_ptr<ActiveSlamSession> session;
  sim::RobotModel robot;
  try {
    ActiveSlamOptions options = options_.session;
    options.guidance.enabled = frontier_action_->isChecked();
    std::unique_ptr<rl::Policy> policy;
    if (!checkpoint.isEmpty()) {
      const std::filesystem::path path = checkpoint.toStdString();
      policy = rl::Policy::Load(path, average_action_->isChecked() ? rl::PolicyWeights::kAverage
                                                                   : rl::PolicyWeights::kTrained);
      options.env = rl::EnvOptionsForPolicy(*policy, path);  // as `asl explore`
    }
    robot = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
    session = std::make_unique<ActiveSlamSession>(window_->document()->spec(), robot,
                                                  std::move(policy), options);
  } catch (const std::exception& error) {
    prompts_.show_error(window_, QStringLiteral("Run Active SLAM"),
                        QString::fromUtf8(error.what()));
    return false;
  }

  map_panel_->Clear();
  camera_panel_->Clear();
  linear_plot_->ClearPoints();
  angular_plot_->ClearPoints();
  latest_.reset();
  latest_drawn_ = true;
  key_up_ = key_down_ = key_left_ = key_right_ = false;
  ActiveSlamWorkerOptions worker_options;
  worker_options.real_time = real_time_action_->isChecked();
  try {
    worker_ = std::make_unique<ActiveSlamWorker>(std::move(session), window_->document()->spec(),
                                                 robot, worker_options);
  } catch (const std::exception& error) {
    prompts_.show_error(window_, QStringLiteral("Run Active SLAM"),
                        QString::fromUtf8(error.what()));
    return false;
  }
  ViewerView view = view3d_panel_->view();
  view.orbit = sim::ViewerCamera::Overview(window_->document()->spec());
  view3d_panel_->ResetView(view);
  view3d_panel_->Clear();
  worker_->SetView(view);
  ActiveSlamWorker* worker = worker_.get();
  // the worker keeps GUI-thread affinity; OutputReady() is emitted on the worker thread, so
  // this connection is queued (explicitly: the notification carries nothing, the outbox does)
  connect(worker, &ActiveSlamWorker::OutputReady, this, &LiveController::TakeWorkerOutput,
          Qt::QueuedConnection);
  thread_ = std::thread([worker] { worker->Run(); });
  fps_clock_.start();
  fps_frames_ = 0;
  frame_timer_.start();
  session_clock_.start();
  session_max_time_s_ = options_.session.max_time_s;
  progress_->setValue(0);
  session_label_ = checkpoint.isEmpty() ? QStringLiteral("teleop") : QStringLiteral("active SLAM");
  progress_->setFormat(QStringLiteral("%1 %p%").arg(session_label_));
  progress_->setVisible(true);
  pause_action_->setChecked(false);
  UpdateActions();
  return true;
}

void LiveController::StopSession() {
  if (!thread_.joinable()) return;
  worker_->RequestStop();
  thread_.join();
  // take what the worker handed out before it stopped (frames, an export) while it still
  // exists; a notification still queued then finds the outbox empty (or the worker gone)
  TakeWorkerOutput();
  DrawLatest();
  frame_timer_.stop();
  disconnect(worker_.get(), nullptr, this, nullptr);
  worker_.reset();
  window_->ClearRunStatus();
  progress_->setVisible(false);
  UpdateActions();
}

void LiveController::SetPaused(bool paused) {
  if (worker_ != nullptr) worker_->SetPaused(paused);
}

void LiveController::SetTeleopCommand(double v_mps, double omega_radps) {
  if (worker_ != nullptr) worker_->SetTeleopCommand(v_mps, omega_radps);
}

void LiveController::ExportMap(const QString& folder) {
  if (worker_ == nullptr) {
    emit ExportFinished(folder, QStringLiteral("no map to export: start Run ▸ Run Active SLAM or "
                                               "Teleop first"));
    return;
  }
  worker_->RequestExport(folder);
}

void LiveController::ExportPlots(const QString& folder) const {
  if (!QDir().mkpath(folder)) {
    throw InputError(folder.toStdString() + ": cannot create the export folder");
  }
  const QDir dir(folder);
  linear_plot_->ExportPng(dir.filePath("velocity_linear.png"));
  linear_plot_->ExportCsv(dir.filePath("velocity_linear.csv"));
  angular_plot_->ExportPng(dir.filePath("velocity_angular.png"));
  angular_plot_->ExportCsv(dir.filePath("velocity_angular.csv"));
}

void LiveController::TakeWorkerOutput() {
  if (worker_ == nullptr) return;  // a notification from a worker already stopped and gone
  ActiveSlamWorkerOutput output = worker_->TakeOutput();
  if (output.frame != nullptr) OnFrame(std::move(output.frame));
  for (const ActiveSlamExport& done : output.exports) emit ExportFinished(done.folder, done.error);
  if (output.failure) {
    prompts_.show_error(window_, QStringLiteral("Active SLAM stopped"), *output.failure);
    emit SessionEnded(*output.failure);
  }
}

void LiveController::OnFrame(std::shared_ptr<const ActiveSlamFrame> frame) {
  // the plots need every step; the panels only the newest frame (drawn by the timer)
  for (const ActiveSlamStep& step : frame->new_steps) {
    linear_plot_->Append(0, step.time_s, step.command.v_mps);
    angular_plot_->Append(0, step.time_s, step.command.omega_radps);
  }
  if (frame->done && (latest_ == nullptr || !latest_->done)) {
    emit SessionEnded(QString::fromStdString(frame->stop_reason));
  }
  latest_ = std::move(frame);
  latest_drawn_ = false;
}

void LiveController::DrawLatest() {
  linear_plot_->Refresh();
  angular_plot_->Refresh();
  if (latest_ == nullptr || latest_drawn_) return;
  latest_drawn_ = true;
  map_panel_->SetMap(latest_->map, latest_->true_trajectory,
                     latest_->frontier.found
                         ? std::optional<Eigen::Vector2d>(latest_->frontier.waypoint_m)
                         : std::nullopt);
  camera_panel_->SetSensors(latest_->camera, latest_->scan);
  view3d_panel_->SetImage(latest_->view);
  ++drawn_frames_;
  ++fps_frames_;
  if (fps_clock_.elapsed() >= 500) {
    fps_ = 1000.0 * fps_frames_ / fps_clock_.restart();
    fps_frames_ = 0;
  }
  window_->SetRunStatus(
      {.sim_time_s = latest_->time_s, .steps_per_s = latest_->steps_per_s, .fps = fps_});
  UpdateProgress();
}

void LiveController::UpdateProgress() {
  if (latest_ == nullptr || session_max_time_s_ <= 0.0) return;
  const double fraction = std::clamp(latest_->time_s / session_max_time_s_, 0.0, 1.0);
  progress_->setValue(static_cast<int>(std::lround(1000.0 * fraction)));
  if (latest_->done) {
    progress_->setFormat(QStringLiteral("%1 done").arg(session_label_));
    return;
  }
  // wall-clock ETA from the rate so far (in real time: about the simulated time left)
  const double elapsed_s = session_clock_.elapsed() / 1000.0;
  const int s =
      static_cast<int>(std::lround(fraction > 0.0 ? elapsed_s * (1.0 - fraction) / fraction : 0.0));
  progress_->setFormat(QStringLiteral("%1 %p%, ETA %2:%3:%4")
                           .arg(session_label_)
                           .arg(s / 3600)
                           .arg((s / 60) % 60, 2, 10, QLatin1Char('0'))
                           .arg(s % 60, 2, 10, QLatin1Char('0')));
}

void LiveController::UpdateActions() {
  const bool active = thread_.joinable();
  pause_action_->setEnabled(active);
  stop_action_->setEnabled(active);
  export_map_action_->setEnabled(active);
}

void LiveController::UpdateTeleopFromKeys() {
  const double v = options_.teleop_speed_mps * ((key_up_ ? 1 : 0) - (key_down_ ? 1 : 0));
  const double omega = options_.teleop_turn_radps * ((key_left_ ? 1 : 0) - (key_right_ ? 1 : 0));
  SetTeleopCommand(v, omega);
}

bool LiveController::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Close && watched == window_) {
    StopSession();  // join the worker before the window goes
  } else if ((event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease ||
              event->type() == QEvent::ShortcutOverride) &&
             worker_ != nullptr && !worker_->has_policy() && watched->isWidgetType() &&
             static_cast<QWidget*>(watched)->window() == window_) {
    auto* key = static_cast<QKeyEvent*>(event);
    const bool pressed = event->type() != QEvent::KeyRelease;
    bool* state = nullptr;
    switch (key->key()) {
      case Qt::Key_Up:
        state = &key_up_;
        break;
      case Qt::Key_Down:
        state = &key_down_;
        break;
      case Qt::Key_Left:
        state = &key_left_;
        break;
      case Qt::Key_Right:
        state = &key_right_;
        break;
      default:
        break;
    }
    if (state != nullptr) {
      if (event->type() == QEvent::ShortcutOverride) {
        event->accept();  // the arrow keys drive the robot, not the editor
        return true;
      }
      if (!key->isAutoRepeat()) {
        *state = pressed;
        UpdateTeleopFromKeys();
      }
      return true;
    }
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace asl::app
