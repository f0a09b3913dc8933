#include "app/gui/train_controller.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QStatusBar>
#include <QThread>
#include <QVBoxLayout>
#include <cmath>
#include <exception>

#include "app/gui/main_window.h"
#include "app/gui/plots/plot_widget.h"
#include "app/gui/world_document.h"

namespace asl::app {
namespace {

TrainPrompts WithDefaults(TrainPrompts prompts) {
  if (!prompts.ask_run_folder) {
    prompts.ask_run_folder = [](QWidget* parent) {
      return QFileDialog::getExistingDirectory(parent, QStringLiteral("Train into run folder"));
    };
  }
  if (!prompts.confirm_stop) {
    prompts.confirm_stop = [](QWidget* parent) {
      return QMessageBox::question(parent, QStringLiteral("Training is running"),
                                   QStringLiteral("Stop the training and save its checkpoint?")) ==
             QMessageBox::Yes;
    };
  }
  if (!prompts.show_error) {
    prompts.show_error = [](QWidget* parent, const QString& title, const QString& message) {
      QMessageBox::warning(parent, title, message);
    };
  }
  return prompts;
}

QString FormatDuration(double seconds) {
  const int s = static_cast<int>(std::lround(seconds));
  return QStringLiteral("%1:%2:%3")
      .arg(s / 3600)
      .arg((s / 60) % 60, 2, 10, QLatin1Char('0'))
      .arg(s % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

TrainController::TrainController(MainWindow* window, const TrainOptions& options,
                                 TrainPrompts prompts)
    : QObject(window), window_(window), options_(options), prompts_(WithDefaults(prompts)) {
  auto* panel = new QWidget;
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(0, 0, 0, 0);
  return_plot_ = new PlotWidget(QStringLiteral("Episode return"), QStringLiteral("episode"),
                                QStringLiteral("return"));
  return_plot_->AddSeries(QStringLiteral("return"), QColor(120, 160, 220));
  return_plot_->AddSeries(
      QStringLiteral("moving average (%1)").arg(options_.moving_average_episodes),
      QColor(20, 60, 180));
  loss_plot_ =
      new PlotWidget(QStringLiteral("Losses"), QStringLiteral("update"), QStringLiteral("value"));
  loss_plot_->AddSeries(QStringLiteral("policy loss"), QColor(200, 40, 40));
  loss_plot_->AddSeries(QStringLiteral("value loss"), QColor(40, 150, 60));
  loss_plot_->AddSeries(QStringLiteral("entropy"), QColor(140, 60, 200));
  loss_plot_->AddSeries(QStringLiteral("epsilon"), QColor(200, 140, 20));
  layout->addWidget(return_plot_);
  layout->addWidget(loss_plot_);
  window_->AddPanel(QStringLiteral("training"), QStringLiteral("Training"), panel,
                    Qt::RightDockWidgetArea);

  progress_ = new QProgressBar;
  progress_->setObjectName("training_progress");
  progress_->setMaximumWidth(260);
  progress_->setVisible(false);
  window_->statusBar()->addPermanentWidget(progress_);

  QMenu* menu = window_->ActionsMenu();
  menu->addSeparator();
  train_action_ = menu->addAction(QStringLiteral("T&rain…"));
  train_action_->setObjectName("action_train");
  train_action_->setStatusTip(QStringLiteral("Train a policy from scratch on the current world"));
  connect(train_action_, &QAction::triggered, this, [this] {
    const QString folder = prompts_.ask_run_folder(window_);
    if (!folder.isEmpty()) StartTraining(folder);
  });
  stop_action_ = menu->addAction(QStringLiteral("Stop trai&ning"));
  stop_action_->setObjectName("action_stop_training");
  stop_action_->setEnabled(false);
  connect(stop_action_, &QAction::triggered, this, &TrainController::StopTraining);

  redraw_timer_.setInterval(options_.redraw_interval_ms);
  connect(&redraw_timer_, &QTimer::timeout, this, [this] {
    return_plot_->Refresh();
    loss_plot_->Refresh();
  });
  window_->installEventFilter(this);
}

TrainController::~TrainController() {
  if (thread_ != nullptr) {
    worker_->RequestStop();
    thread_->wait();
    delete thread_;
  }
}

bool TrainController::StartTraining(const QString& run_folder) {
  StopTraining();
  rl::ExplorationRun run;
  run.env = options_.env;
  run.trainer = options_.trainer;
  run.trainer.run_dir = run_folder.toStdString();
  run.world_path = window_->document()->file_path().toStdString();
  try {
    rl::Validate(run.trainer);
  } catch (const std::exception& error) {
    prompts_.show_error(window_, QStringLiteral("Train"), QString::fromUtf8(error.what()));
    return false;
  }
  rl::PrepareProcessForTraining();
  return_plot_->ClearPoints();
  loss_plot_->ClearPoints();
  returns_.clear();
  return_sum_ = 0.0;
  worker_ = std::make_unique<TrainingWorker>(window_->document()->spec(), run);
  TrainingWorker* worker = worker_.get();
  connect(worker, &TrainingWorker::Episode, this, &TrainController::OnEpisode);
  connect(worker, &TrainingWorker::Update, this, &TrainController::OnUpdate);
  connect(worker, &TrainingWorker::Finished, this,
          [this](const QString& checkpoint, bool stopped, const QString& error) {
            Join();
            if (!error.isEmpty()) {
              prompts_.show_error(window_, QStringLiteral("Training stopped"), error);
            } else {
              last_checkpoint_ = checkpoint;
              window_->statusBar()->showMessage(
                  QStringLiteral("Training %1; checkpoint %2")
                      .arg(stopped ? QStringLiteral("stopped") : QStringLiteral("finished"),
                           checkpoint),
                  8000);
            }
            emit TrainingFinished(checkpoint, stopped, error);
          });
  thread_ = QThread::create([worker] { worker->Run(); });
  thread_->setObjectName("training_worker");
  thread_->start();
  clock_.start();
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setFormat(QStringLiteral("training %p%"));
  progress_->setVisible(true);
  redraw_timer_.start();
  train_action_->setEnabled(false);
  stop_action_->setEnabled(true);
  return true;
}

void TrainController::Join() {
  if (thread_ == nullptr) return;
  thread_->wait();
  delete thread_;
  thread_ = nullptr;
  QCoreApplication::sendPostedEvents(this);  // the last episodes and updates
  return_plot_->Refresh();
  loss_plot_->Refresh();
  redraw_timer_.stop();
  progress_->setVisible(false);
  train_action_->setEnabled(true);
  stop_action_->setEnabled(false);
}

void TrainController::StopTraining() {
  if (thread_ == nullptr) return;
  worker_->RequestStop();
  thread_->wait();
  // deliver Finished (and the stats before it) now that the thread is done
  QCoreApplication::sendPostedEvents(this);
  Join();
}

void TrainController::OnEpisode(const rl::EpisodeStats& stats) {
  returns_.push_back(stats.episode_return);
  return_sum_ += stats.episode_return;
  const size_t window = static_cast<size_t>(std::max(1, options_.moving_average_episodes));
  if (returns_.size() > window) return_sum_ -= returns_[returns_.size() - 1 - window];
  const double average = return_sum_ / static_cast<double>(std::min(window, returns_.size()));
  return_plot_->Append(0, static_cast<double>(stats.episode + 1), stats.episode_return);
  return_plot_->Append(1, static_cast<double>(stats.episode + 1), average);
}

void TrainController::OnUpdate(const rl::UpdateStats& stats) {
  const double x = static_cast<double>(stats.update);
  loss_plot_->Append(0, x, stats.policy_loss);
  loss_plot_->Append(1, x, stats.value_loss);
  loss_plot_->Append(2, x, stats.entropy);
  loss_plot_->Append(3, x, stats.clip_epsilon);
  const double fraction = std::clamp(
      static_cast<double>(stats.env_steps) / static_cast<double>(options_.trainer.total_steps), 0.0,
      1.0);
  progress_->setValue(static_cast<int>(std::lround(1000.0 * fraction)));
  const double elapsed_s = clock_.elapsed() / 1000.0;
  const double eta_s = fraction > 0.0 ? elapsed_s * (1.0 - fraction) / fraction : 0.0;
  progress_->setFormat(QStringLiteral("training %p%, ETA %1").arg(FormatDuration(eta_s)));
}

bool TrainController::eventFilter(QObject* watched, QEvent* event) {
  if (watched == window_ && event->type() == QEvent::Close && thread_ != nullptr) {
    if (!prompts_.confirm_stop(window_)) {
      event->ignore();
      return true;  // keep training, keep the window
    }
    StopTraining();
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace asl::app
