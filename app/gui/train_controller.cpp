#include "app/gui/train_controller.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <sstream>

#include "app/gui/live_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/plots/plot_widget.h"
#include "app/gui/world_document.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "rl/checkpoint.h"
#include "sim/world_io.h"

namespace asl::app {
namespace {

constexpr const char* kFinishedRunsKey = "runs/finished";
constexpr const char* kFineTuneGroup = "finetune_dialog";
constexpr int kMaxFinishedRuns = 12;

// Fine-tune's default dialog: source checkpoint, steps and run folder.
std::optional<FineTuneChoice> AskFineTune(QWidget* parent, const FineTuneChoice& defaults) {
  QDialog dialog(parent);
  dialog.setWindowTitle(QStringLiteral("Fine-tune on this world"));
  auto* layout = new QVBoxLayout(&dialog);
  auto* form = new QFormLayout;
  layout->addLayout(form);
  const auto browse_row = [&](QLineEdit* edit, bool folder, const QString& title) {
    auto* row = new QWidget;
    auto* row_layout = new QHBoxLayout(row);
    row_layout->setContentsMargins(0, 0, 0, 0);
    row_layout->addWidget(edit, 1);
    auto* button = new QPushButton(QStringLiteral("Browse…"));
    row_layout->addWidget(button);
    QObject::connect(button, &QPushButton::clicked, edit, [edit, folder, title] {
      const QString chosen =
          folder ? QFileDialog::getExistingDirectory(edit, title, edit->text())
                 : QFileDialog::getOpenFileName(edit, title, edit->text(),
                                                QStringLiteral("Checkpoints (*.ckpt);;All (*)"));
      if (!chosen.isEmpty()) edit->setText(chosen);
    });
    return row;
  };
  auto* source = new QLineEdit(defaults.source_checkpoint);
  source->setPlaceholderText(QStringLiteral("a checkpoint trained on another world"));
  form->addRow(QStringLiteral("&Source checkpoint"),
               browse_row(source, false, QStringLiteral("Source checkpoint")));
  auto* steps = new QLineEdit(QString::number(defaults.total_steps));
  form->addRow(QStringLiteral("S&teps"), steps);
  auto* folder = new QLineEdit(defaults.run_folder);
  folder->setPlaceholderText(QStringLiteral("e.g. runs/complex-transfer"));
  form->addRow(QStringLiteral("&Run folder"),
               browse_row(folder, true, QStringLiteral("Fine-tune into run folder")));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(QStringLiteral("Fine-tune"));
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  layout->addWidget(buttons);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  return FineTuneChoice{.source_checkpoint = source->text().trimmed(),
                        .total_steps = steps->text().trimmed().toLongLong(),
                        .run_folder = folder->text().trimmed()};
}

TrainPrompts WithDefaults(TrainPrompts prompts) {
  if (!prompts.ask_train_setup) {
    prompts.ask_train_setup = [](QWidget* parent, const TrainSetup& defaults,
                                 const QString& current_world) -> std::optional<TrainSetup> {
      TrainDialog dialog(defaults, current_world, parent);
      if (dialog.exec() != QDialog::Accepted) return std::nullopt;
      return dialog.setup();
    };
  }
  if (!prompts.ask_trainer_options) {
    prompts.ask_trainer_options =
        [](QWidget* parent,
           const rl::TrainerOptions& current) -> std::optional<rl::TrainerOptions> {
      TrainerSettingsDialog dialog(current, parent);
      if (dialog.exec() != QDialog::Accepted) return std::nullopt;
      return dialog.options();
    };
  }
  if (!prompts.ask_finetune) prompts.ask_finetune = AskFineTune;
  if (!prompts.ask_overlay_folder) {
    prompts.ask_overlay_folder = [](QWidget* parent) {
      return QFileDialog::getExistingDirectory(
          parent, QStringLiteral("Overlay a run (its folder, with episodes.csv)"));
    };
  }
  if (!prompts.ask_save_checkpoint) {
    prompts.ask_save_checkpoint = [](QWidget* parent) {
      return QFileDialog::getSaveFileName(parent, QStringLiteral("Save checkpoint as"), QString(),
                                          QStringLiteral("Checkpoints (*.ckpt)"));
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

// Two paths name the same file (both empty counts as the same unsaved world).
bool SameFile(const QString& a, const QString& b) {
  if (a.isEmpty() || b.isEmpty()) return a.isEmpty() && b.isEmpty();
  const QFileInfo fa(a), fb(b);
  const QString ca = fa.canonicalFilePath(), cb = fb.canonicalFilePath();
  if (!ca.isEmpty() && !cb.isEmpty()) return ca == cb;
  return fa.absoluteFilePath() == fb.absoluteFilePath();
}

// The moving average of `values` over `window`, as (x0 + i, average) points.
std::vector<QPointF> MovingAverage(const std::vector<EpisodeRow>& rows, int window,
                                   double (*value)(const EpisodeRow&)) {
  std::vector<QPointF> points;
  points.reserve(rows.size());
  double sum = 0.0;
  const size_t w = static_cast<size_t>(std::max(1, window));
  for (size_t i = 0; i < rows.size(); ++i) {
    sum += value(rows[i]);
    if (i >= w) sum -= value(rows[i - w]);
    points.emplace_back(static_cast<double>(rows[i].episode + 1),
                        sum / static_cast<double>(std::min(w, i + 1)));
  }
  return points;
}

}  // namespace

std::vector<EpisodeRow> ReadEpisodesCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(path.string() +
                     ": cannot open (a run folder holds episodes.csv once an episode finished)");
  }
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string() + ": empty file, no header line");
  // the columns by name, so that added columns do not break the overlay
  std::vector<std::string> names;
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) names.push_back(name);
  }
  const auto column = [&](const char* name) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      throw InputError(path.string() + ": line 1: no column '" + name +
                       "' (expected the header rl::Trainer writes: episode,env_steps,...)");
    }
    return static_cast<size_t>(it - names.begin());
  };
  const size_t episode_col = column("episode"), return_col = column("return"),
               length_col = column("length");
  std::vector<EpisodeRow> rows;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream row(line);
    std::string field;
    while (std::getline(row, field, ',')) fields.push_back(field);
    if (fields.size() != names.size()) {
      // the last line of a killed run may be partial: ignore it, but nothing before it
      if (in.peek() == std::char_traits<char>::eof()) break;
      throw InputError(path.string() + ": line " + std::to_string(line_number) + ": " +
                       std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(names.size()));
    }
    try {
      size_t used = 0;
      EpisodeRow parsed;
      parsed.episode = std::stoll(fields[episode_col], &used);
      parsed.episode_return = std::stod(fields[return_col]);
      parsed.length = std::stoi(fields[length_col]);
      if (!std::isfinite(parsed.episode_return) || parsed.length < 0)
        throw std::invalid_argument("");
      rows.push_back(parsed);
    } catch (const std::exception&) {
      throw InputError(path.string() + ": line " + std::to_string(line_number) +
                       ": episode, return and length must be numbers (got '" + line + "')");
    }
  }
  return rows;
}

TrainController::TrainController(MainWindow* window, const TrainOptions& options,
                                 TrainPrompts prompts)
    : QObject(window), window_(window), options_(options), prompts_(WithDefaults(prompts)) {
  options_.trainer = TrainerSettingsDialog::Load(window_->settings(), options_.trainer);
  auto* panel = new QWidget;
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(0, 0, 0, 0);
  return_plot_ = new PlotWidget(QStringLiteral("Episode return"), QStringLiteral("episode"),
                                QStringLiteral("return"));
  return_plot_->setObjectName("return_plot");
  return_plot_->AddSeries(QStringLiteral("return"), QColor(120, 160, 220));
  return_plot_->AddSeries(
      QStringLiteral("moving average (%1)").arg(options_.moving_average_episodes),
      QColor(20, 60, 180));
  reward_plot_ = new PlotWidget(QStringLiteral("Average instantaneous reward"),
                                QStringLiteral("episode"), QStringLiteral("reward / step"));
  reward_plot_->setObjectName("reward_plot");
  reward_plot_->AddSeries(QStringLiteral("return / length"), QColor(240, 170, 110));
  reward_plot_->AddSeries(
      QStringLiteral("moving average (%1)").arg(options_.moving_average_episodes),
      QColor(200, 90, 0));
  loss_plot_ =
      new PlotWidget(QStringLiteral("Losses"), QStringLiteral("update"), QStringLiteral("value"));
  loss_plot_->setObjectName("loss_plot");
  loss_plot_->AddSeries(QStringLiteral("policy loss"), QColor(200, 40, 40));
  loss_plot_->AddSeries(QStringLiteral("value loss"), QColor(40, 150, 60));
  loss_plot_->AddSeries(QStringLiteral("entropy"), QColor(140, 60, 200));
  loss_plot_->AddSeries(QStringLiteral("epsilon"), QColor(200, 140, 20));
  // the learner's live trace: each minibatch at its fraction of the update in progress, so the
  // plot moves while the actors wait (the per-update points above are these steps' means)
  loss_plot_->AddSeries(QStringLiteral("policy loss, per minibatch"), QColor(235, 150, 150));
  loss_plot_->AddSeries(QStringLiteral("value loss, per minibatch"), QColor(150, 205, 160));
  live_plot_ = new PlotWidget(QStringLiteral("Env 0, step by step"), QStringLiteral("env 0 step"),
                              QStringLiteral("reward, v (m/s)"));
  live_plot_->setObjectName("live_plot");
  live_plot_->AddSeries(QStringLiteral("reward"), QColor(200, 90, 0));
  live_plot_->AddSeries(QStringLiteral("v"), QColor(30, 110, 220));
  live_plot_->SetMaxPoints(options_.live_trace_steps);
  layout->addWidget(return_plot_);
  layout->addWidget(reward_plot_);
  layout->addWidget(loss_plot_);
  layout->addWidget(live_plot_);
  window_->AddPanel(QStringLiteral("training"), QStringLiteral("Training"), panel,
                    Qt::RightDockWidgetArea);

  progress_ = new QProgressBar;
  progress_->setObjectName("training_progress");
  progress_->setMaximumWidth(260);
  progress_->setVisible(false);
  window_->statusBar()->addPermanentWidget(progress_);

  CreateActions();
  redraw_timer_.setInterval(options_.redraw_interval_ms);
  connect(&redraw_timer_, &QTimer::timeout, this, &TrainController::OnTimer);
  window_->installEventFilter(this);
}

void TrainController::CreateActions() {
  QMenu* menu = window_->ActionsMenu();
  menu->addSeparator();
  train_action_ = menu->addAction(QStringLiteral("T&rain…"));
  train_action_->setObjectName("action_train");
  train_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
  train_action_->setStatusTip(
      QStringLiteral("Train a policy from scratch (algorithm, steps, "
                     "world, seed, observation, run folder)"));
  connect(train_action_, &QAction::triggered, this, [this] {
    const QString current = window_->document()->file_path();
    const std::optional<TrainSetup> setup =
        prompts_.ask_train_setup(window_, TrainSetup::Load(window_->settings()), current);
    if (setup) StartTraining(*setup);
  });
  finetune_action_ = menu->addAction(QStringLiteral("&Fine-tune…"));
  finetune_action_->setObjectName("action_finetune");
  finetune_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));
  finetune_action_->setStatusTip(QStringLiteral(
      "Transfer: start from a policy trained on another world and train on this one"));
  connect(finetune_action_, &QAction::triggered, this, [this] {
    QSettings& settings = window_->settings();
    FineTuneChoice defaults;
    defaults.source_checkpoint = DefaultFineTuneSource();
    settings.beginGroup(kFineTuneGroup);
    defaults.total_steps = settings.value("total_steps", defaults.total_steps).toLongLong();
    defaults.run_folder = settings.value("run_folder").toString();
    settings.endGroup();
    const std::optional<FineTuneChoice> choice = prompts_.ask_finetune(window_, defaults);
    if (!choice) return;
    settings.beginGroup(kFineTuneGroup);
    settings.setValue("total_steps", choice->total_steps);
    settings.setValue("run_folder", choice->run_folder);
    settings.endGroup();
    StartFineTune(*choice);
  });
  stop_action_ = menu->addAction(QStringLiteral("Stop trai&ning"));
  stop_action_->setObjectName("action_stop_training");
  stop_action_->setEnabled(false);
  connect(stop_action_, &QAction::triggered, this, &TrainController::StopTraining);
  settings_action_ = menu->addAction(QStringLiteral("Training &settings…"));
  settings_action_->setObjectName("action_training_settings");
  settings_action_->setStatusTip(
      QStringLiteral("PPO hyperparameters, environments and threads (as asl train --config)"));
  connect(settings_action_, &QAction::triggered, this, [this] {
    const std::optional<rl::TrainerOptions> chosen =
        prompts_.ask_trainer_options(window_, options_.trainer);
    if (chosen) SetTrainerOptions(*chosen);
  });

  auto* overlay = new QAction(QStringLiteral("O&verlay run…"), this);
  overlay->setObjectName("action_overlay_run");
  overlay->setStatusTip(
      QStringLiteral("Draw another run's episodes.csv beside the live training curves"));
  connect(overlay, &QAction::triggered, this, [this] {
    const QString folder = prompts_.ask_overlay_folder(window_);
    if (!folder.isEmpty()) OverlayRun(folder);
  });
  window_->AddFileAction(overlay);
  auto* save = new QAction(QStringLiteral("Save chec&kpoint…"), this);
  save->setObjectName("action_save_checkpoint");
  save->setStatusTip(QStringLiteral("Copy the running or last run's checkpoint to a file"));
  connect(save, &QAction::triggered, this, [this] {
    const QString path = prompts_.ask_save_checkpoint(window_);
    if (!path.isEmpty()) SaveCheckpoint(path);
  });
  window_->AddFileAction(save);
}

TrainController::~TrainController() {
  if (thread_.joinable()) {
    worker_->RequestStop();
    thread_.join();
  }
}

bool TrainController::SetTrainerOptions(const rl::TrainerOptions& options) {
  try {
    options_.trainer = TrainerSettingsDialog::Validated(options);
  } catch (const std::exception& error) {
    prompts_.show_error(window_, QStringLiteral("Training settings"),
                        QString::fromUtf8(error.what()));
    return false;
  }
  TrainerSettingsDialog::Save(window_->settings(), options_.trainer);
  return true;
}

bool TrainController::StartTraining(const QString& run_folder) {
  rl::ExplorationRun run;
  run.env = options_.env;
  run.trainer = options_.trainer;
  run.trainer.run_dir = run_folder.toStdString();
  run.world_path = window_->document()->file_path().toStdString();
  return Launch(std::move(run), window_->document()->spec(), QStringLiteral("Train"));
}

bool TrainController::StartTraining(const TrainSetup& setup) {
  setup.Save(window_->settings());
  rl::ExplorationRun run;
  run.env = options_.env;
  run.env.use_depth = setup.use_depth;
  run.env.include_state = setup.include_state;
  run.env.camera.horizontal_fov_deg = setup.camera_fov_deg;
  run.env.range_sectors = setup.range_sectors;
  run.env.range_history = setup.range_history;
  run.trainer = options_.trainer;
  run.trainer.total_steps = setup.total_steps;
  run.trainer.seed = setup.seed;
  run.trainer.run_dir = setup.run_folder.toStdString();
  sim::WorldSpec world;
  const QString current = window_->document()->file_path();
  try {
    run.trainer.network.algo = rl::ParseAlgo(setup.algo.toStdString());
    if (setup.world_path.isEmpty() || SameFile(setup.world_path, current)) {
      run.world_path = current.toStdString();
      world = window_->document()->spec();  // with its unsaved edits
    } else {
      run.world_path = setup.world_path.toStdString();
      world = sim::LoadWorld(run.world_path);
    }
  } catch (const std::exception& error) {
    prompts_.show_error(window_, QStringLiteral("Train"), QString::fromUtf8(error.what()));
    return false;
  }
  return Launch(std::move(run), world, QStringLiteral("Train"));
}

bool TrainController::StartFineTune(const FineTuneChoice& choice) {
  rl::ExplorationRun run;
  run.env = options_.env;
  run.trainer = options_.trainer;
  run.trainer.total_steps = choice.total_steps;
  run.trainer.run_dir = choice.run_folder.toStdString();
  run.world_path = window_->document()->file_path().toStdString();
  try {
    if (choice.source_checkpoint.isEmpty()) {
      throw InputError(
          "Fine-tune needs a source checkpoint: train a policy on another world "
          "first, or choose a .ckpt file");
    }
    // as `asl finetune`: the network, observations and env of the source; the trainer copies
    // its tensors
    rl::PrepareFineTune(choice.source_checkpoint.toStdString(), run);
  } catch (const std::exception& error) {
    prompts_.show_error(window_, QStringLiteral("Fine-tune"), QString::fromUtf8(error.what()));
    return false;
  }
  return Launch(std::move(run), window_->document()->spec(), QStringLiteral("Fine-tune"));
}

bool TrainController::Launch(rl::ExplorationRun run, const sim::WorldSpec& world,
                             const QString& title) {
  StopTraining();
  if (run.trainer.run_dir.empty()) {
    prompts_.show_error(window_, title, QStringLiteral("Choose a run folder."));
    return false;
  }
  try {
    rl::Validate(run.trainer);
  } catch (const std::exception& error) {
    prompts_.show_error(window_, title, QString::fromUtf8(error.what()));
    return false;
  }
  rl::PrepareProcessForTraining();
  return_plot_->ClearPoints();
  reward_plot_->ClearPoints();
  loss_plot_->ClearPoints();
  live_plot_->ClearPoints();
  ApplyOverlay();
  returns_.clear();
  return_sum_ = 0.0;
  rewards_.clear();
  reward_sum_ = 0.0;
  data_ticks_ = 0;
  live_data_ticks_ = 0;
  longest_data_gap_ms_ = 0;
  last_data_tick_.invalidate();
  total_steps_ = run.trainer.total_steps;
  run_world_ = QString::fromStdString(run.world_path);
  last_run_ = run;
  const bool finetune = !run.trainer.transfer.source_checkpoint.empty();
  const QString source = QString::fromStdString(run.trainer.transfer.source_checkpoint);
  worker_ = std::make_unique<TrainingWorker>(world, std::move(run));
  TrainingWorker* worker = worker_.get();
  // episodes and updates are taken on the redraw timer; the worker's signals only announce the
  // start and the end (emitted on the training thread: queued), their data is in outcome()
  connect(worker, &TrainingWorker::Started, this, [this, finetune, source] {
    if (worker_ == nullptr) return;
    const TrainingOutcome outcome = worker_->outcome();
    const int copied = outcome.transfer_copied, skipped = outcome.transfer_skipped;
    if (finetune) {
      window_->statusBar()->showMessage(
          QStringLiteral("Fine-tuning from %1: %2 tensors copied, %3 kept as initialised")
              .arg(source)
              .arg(copied)
              .arg(skipped),
          15000);
    }
    emit TrainingStarted(copied, skipped);
  });
  connect(worker, &TrainingWorker::Finished, this, [this, title] { FinishRun(title); });
  thread_ = std::thread([worker] { worker->Run(); });
  run_active_ = true;
  clock_.start();
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setFormat(QStringLiteral("%1 %p%").arg(title.toLower()));
  progress_->setVisible(true);
  redraw_timer_.start();
  train_action_->setEnabled(false);
  finetune_action_->setEnabled(false);
  stop_action_->setEnabled(true);
  return true;
}

bool TrainController::Join() {
  if (!run_active_) return false;
  run_active_ = false;
  if (thread_.joinable()) thread_.join();
  OnTimer();  // the last episodes, updates and steps
  redraw_timer_.stop();
  progress_->setVisible(false);
  train_action_->setEnabled(true);
  finetune_action_->setEnabled(true);
  stop_action_->setEnabled(false);
  return true;
}

void TrainController::FinishRun(const QString& title) {
  if (worker_ == nullptr || !Join()) return;  // reported already (StopTraining, a new run)
  const TrainingOutcome outcome = worker_->outcome();
  if (!outcome.error.isEmpty()) {
    prompts_.show_error(window_, QStringLiteral("%1 stopped").arg(title), outcome.error);
  } else {
    last_checkpoint_ = outcome.checkpoint;
    RememberRun(outcome.checkpoint, run_world_);
    window_->statusBar()->showMessage(
        QStringLiteral("%1 %2; checkpoint %3")
            .arg(title, outcome.stopped ? QStringLiteral("stopped") : QStringLiteral("finished"),
                 outcome.checkpoint),
        8000);
  }
  emit TrainingFinished(outcome.checkpoint, outcome.stopped, outcome.error);
}

void TrainController::StopTraining() {
  if (!thread_.joinable()) return;
  worker_->RequestStop();
  thread_.join();
  // deliver Finished (FinishRun reports the outcome) now that the thread is done; Join then
  // tidies up should it not have come
  QCoreApplication::sendPostedEvents(this);
  Join();
}

void TrainController::OnTimer() {
  // env 0's steps since the last tick: the live trace, new data between updates
  if (worker_ != nullptr) {
    // the episodes and updates since the last tick (all of them, in order)
    for (const rl::EpisodeStats& stats : worker_->TakeEpisodes()) OnEpisode(stats);
    for (const rl::UpdateStats& stats : worker_->TakeUpdates()) OnUpdate(stats);
    const std::vector<TrainingStep> steps = worker_->TakeLiveSteps();
    live_data_ticks_ += steps.empty() ? 0 : 1;
    for (const TrainingStep& step : steps) {
      live_plot_->Append(0, static_cast<double>(step.step), step.reward);
      live_plot_->Append(1, static_cast<double>(step.step), step.v_mps);
    }
    // and the learner's gradient steps since the last tick
    for (const rl::GradientStepStats& step : worker_->TakeGradientSteps()) {
      const double x = static_cast<double>(step.update - 1) +
                       static_cast<double>(step.step) / std::max(1, step.steps_in_update);
      loss_plot_->Append(4, x, step.policy_loss);
      loss_plot_->Append(5, x, step.value_loss);
    }
  }
  bool drew = return_plot_->Refresh();
  drew = reward_plot_->Refresh() || drew;
  drew = loss_plot_->Refresh() || drew;
  drew = live_plot_->Refresh() || drew;
  if (drew && thread_.joinable()) {
    ++data_ticks_;
    if (last_data_tick_.isValid()) {
      longest_data_gap_ms_ = std::max(longest_data_gap_ms_, last_data_tick_.elapsed());
    }
    last_data_tick_.start();
  }
  // the ETA between updates too (the progress itself moves per update)
  if (thread_.joinable() && progress_->value() > 0) {
    const double fraction = progress_->value() / 1000.0;
    const double elapsed_s = clock_.elapsed() / 1000.0;
    progress_->setFormat(
        QStringLiteral("%1 %p%, ETA %2")
            .arg(progress_->format().section(' ', 0, 0),
                 FormatDuration(std::max(0.0, elapsed_s * (1.0 - fraction) / fraction))));
  }
}

void TrainController::OnEpisode(const rl::EpisodeStats& stats) {
  const size_t window = static_cast<size_t>(std::max(1, options_.moving_average_episodes));
  const double x = static_cast<double>(stats.episode + 1);
  returns_.push_back(stats.episode_return);
  return_sum_ += stats.episode_return;
  if (returns_.size() > window) return_sum_ -= returns_[returns_.size() - 1 - window];
  return_plot_->Append(0, x, stats.episode_return);
  return_plot_->Append(1, x, return_sum_ / static_cast<double>(std::min(window, returns_.size())));
  // the paper's Fig. 13: the reward per step, averaged over the episode
  const double reward = stats.length > 0 ? stats.episode_return / stats.length : 0.0;
  rewards_.push_back(reward);
  reward_sum_ += reward;
  if (rewards_.size() > window) reward_sum_ -= rewards_[rewards_.size() - 1 - window];
  reward_plot_->Append(0, x, reward);
  reward_plot_->Append(1, x, reward_sum_ / static_cast<double>(std::min(window, rewards_.size())));
}

void TrainController::OnUpdate(const rl::UpdateStats& stats) {
  const double x = static_cast<double>(stats.update);
  loss_plot_->Append(0, x, stats.policy_loss);
  loss_plot_->Append(1, x, stats.value_loss);
  loss_plot_->Append(2, x, stats.entropy);
  loss_plot_->Append(3, x, stats.clip_epsilon);
  const double fraction = std::clamp(static_cast<double>(stats.env_steps) /
                                         static_cast<double>(std::max<int64_t>(1, total_steps_)),
                                     0.0, 1.0);
  progress_->setValue(static_cast<int>(std::lround(1000.0 * fraction)));
}

bool TrainController::OverlayRun(const QString& run_folder) {
  std::vector<EpisodeRow> rows;
  try {
    rows = ReadEpisodesCsv(std::filesystem::path(run_folder.toStdString()) /
                           rl::Trainer::kEpisodesFile);
    if (rows.empty()) {
      throw InputError(run_folder.toStdString() +
                       "/episodes.csv: no episodes yet (nothing to overlay)");
    }
  } catch (const std::exception& error) {
    prompts_.show_error(window_, QStringLiteral("Overlay run"), QString::fromUtf8(error.what()));
    return false;
  }
  overlay_name_ = QDir(run_folder).dirName();
  const int window = options_.moving_average_episodes;
  overlay_return_ =
      MovingAverage(rows, window, [](const EpisodeRow& r) { return r.episode_return; });
  overlay_reward_ = MovingAverage(rows, window, [](const EpisodeRow& r) {
    return r.length > 0 ? r.episode_return / r.length : 0.0;
  });
  ApplyOverlay();
  OnTimer();
  window_->statusBar()->showMessage(
      QStringLiteral("Overlaid %1 (%2 episodes)").arg(run_folder).arg(rows.size()), 8000);
  return true;
}

void TrainController::ApplyOverlay() {
  if (overlay_name_.isEmpty()) return;
  const QString name =
      QStringLiteral("%1 (avg %2)").arg(overlay_name_).arg(options_.moving_average_episodes);
  if (overlay_return_series_ < 0) {
    overlay_return_series_ = return_plot_->AddSeries(name, QColor(60, 60, 60));
    overlay_reward_series_ = reward_plot_->AddSeries(name, QColor(60, 60, 60));
  }
  return_plot_->SetSeriesName(overlay_return_series_, name);
  reward_plot_->SetSeriesName(overlay_reward_series_, name);
  return_plot_->SetPoints(overlay_return_series_, overlay_return_);
  reward_plot_->SetPoints(overlay_reward_series_, overlay_reward_);
}

bool TrainController::SaveCheckpoint(const QString& path) {
  // the running run's latest checkpoint on disk, else the last finished one
  QString source = last_checkpoint_;
  if (thread_.joinable() && last_run_) {
    const std::filesystem::path running =
        std::filesystem::path(last_run_->trainer.run_dir) / rl::Trainer::kCheckpointFile;
    if (std::filesystem::exists(running)) source = QString::fromStdString(running.string());
  }
  try {
    if (source.isEmpty()) {
      throw InputError(
          "no checkpoint to save yet: train or fine-tune a policy first (a running "
          "run writes its first checkpoint after a few updates)");
    }
    WriteFileAtomically(path.toStdString(), ReadFile(source.toStdString()));
  } catch (const std::exception& error) {
    prompts_.show_error(window_, QStringLiteral("Save checkpoint"),
                        QString::fromUtf8(error.what()));
    return false;
  }
  window_->statusBar()->showMessage(QStringLiteral("Checkpoint saved to %1").arg(path), 8000);
  return true;
}

void TrainController::RememberRun(const QString& checkpoint, const QString& world) {
  std::vector<FinishedRun> runs = FinishedRuns();
  std::erase_if(runs, [&](const FinishedRun& r) { return SameFile(r.checkpoint, checkpoint); });
  runs.insert(runs.begin(), {QFileInfo(checkpoint).absoluteFilePath(),
                             world.isEmpty() ? QString() : QFileInfo(world).absoluteFilePath()});
  if (runs.size() > kMaxFinishedRuns) runs.resize(kMaxFinishedRuns);
  QSettings& settings = window_->settings();
  settings.beginWriteArray(kFinishedRunsKey, static_cast<int>(runs.size()));
  for (size_t i = 0; i < runs.size(); ++i) {
    settings.setArrayIndex(static_cast<int>(i));
    settings.setValue("checkpoint", runs[i].checkpoint);
    settings.setValue("world", runs[i].world);
  }
  settings.endArray();
}

std::vector<FinishedRun> TrainController::FinishedRuns() const {
  QSettings& settings = window_->settings();
  std::vector<FinishedRun> runs;
  const int n = settings.beginReadArray(kFinishedRunsKey);
  for (int i = 0; i < n; ++i) {
    settings.setArrayIndex(i);
    runs.push_back({settings.value("checkpoint").toString(), settings.value("world").toString()});
  }
  settings.endArray();
  return runs;
}

QString TrainController::DefaultFineTuneSource() const {
  const QString current = window_->document()->file_path();
  for (const FinishedRun& run : FinishedRuns()) {
    if (!SameFile(run.world, current) && QFileInfo(run.checkpoint).isFile()) {
      return run.checkpoint;
    }
  }
  return {};
}

bool TrainController::eventFilter(QObject* watched, QEvent* event) {
  if (watched == window_ && event->type() == QEvent::Close && thread_.joinable()) {
    if (!prompts_.confirm_stop(window_)) {
      event->ignore();
      return true;  // keep training, keep the window
    }
    StopTraining();
  }
  return QObject::eventFilter(watched, event);
}

void ConnectTrainingToLive(TrainController* train, LiveController* live) {
  QObject::connect(train, &TrainController::TrainingFinished, live,
                   [live](const QString& checkpoint, bool, const QString& error) {
                     if (error.isEmpty() && !checkpoint.isEmpty()) live->SetPolicy(checkpoint);
                   });
}

}  // namespace asl::app
