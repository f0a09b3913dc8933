// The training actions beyond Train from scratch: the Train dialog's values reach the run,
// the settings dialog validates as `asl train --config`, Fine-tune copies a source run's
// tensors and plots its rewards, Overlay run draws another run's episodes.csv, and Save / Load
// checkpoint (a corrupt file keeps the previous policy). Tiny budgets: seconds per run.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/gui/live_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/plots/plot_widget.h"
#include "app/gui/train_controller.h"
#include "app/gui/train_dialogs.h"
#include "app/gui/world_document.h"
#include "common/atomic_file.h"
#include "rl/checkpoint.h"
#include "rl/exploration_run.h"

#include "test_support.h"

namespace asl::app {

using testing::FakePrompts;
using testing::WorldPath;
using testing::WriteText;

class TrainActionsTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void trainDialogValuesReachTheRun();
  void settingsDialogValidatesLikeTheCli();
  void fineTuneFromATinySourceRunCopiesTensors();
  void overlayDrawsARunsEpisodesCsv();
  void saveAndLoadCheckpoint();

 private:
  void MakeWindow();
  /// Trains `steps` steps into `folder` from the dialog's path, waits for the end.
  bool TrainTiny(const QString& folder, int64_t steps, const QString& algo = "rppo");

  std::unique_ptr<QTemporaryDir> folder_;
  FakePrompts::Record record_;
  UserPrompts::SaveChoice save_choice_ = UserPrompts::SaveChoice::kDiscard;
  QString open_path_;
  QString save_path_;
  QStringList errors_;
  std::optional<TrainSetup> next_setup_;
  std::optional<FineTuneChoice> next_finetune_;
  QString next_file_;  ///< what the overlay / save / load file prompts answer
  std::unique_ptr<MainWindow> window_;
  TrainController* train_ = nullptr;
  LiveController* live_ = nullptr;
};

void TrainActionsTest::init() {
  folder_ = std::make_unique<QTemporaryDir>();
  errors_.clear();
  next_setup_.reset();
  next_finetune_.reset();
  next_file_.clear();
  MakeWindow();
}

void TrainActionsTest::cleanup() {
  window_.reset();
  train_ = nullptr;
  live_ = nullptr;
}

void TrainActionsTest::MakeWindow() {
  window_ = std::make_unique<MainWindow>(
      MainWindowOptions{.settings_path = folder_->filePath("settings.ini"),
                        .restore_layout = false},
      std::make_unique<FakePrompts>(&record_, &save_choice_, &open_path_, &save_path_));
  TrainOptions options;
  // a tiny budget: 2 envs × 16-step rollouts, 8-step episodes, one thread per role
  options.env.max_steps = 8;
  options.trainer.num_envs = 2;
  options.trainer.actor_threads = 1;
  options.trainer.learner_threads = 1;
  options.trainer.ppo.rollout_length = 16;
  options.trainer.ppo.minibatch_size = 16;
  options.trainer.ppo.num_minibatches = 2;
  const auto show_error = [this](QWidget*, const QString& title, const QString& message) {
    errors_ << title + ": " + message;
  };
  TrainPrompts prompts;
  prompts.show_error = show_error;
  prompts.ask_train_setup = [this](QWidget*, const TrainSetup&, const QString&) {
    return next_setup_;
  };
  prompts.ask_finetune = [this](QWidget*, const FineTuneChoice& defaults) {
    // the default source is what the action offers; the test's choice fills the rest
    std::optional<FineTuneChoice> choice = next_finetune_;
    if (choice && choice->source_checkpoint.isEmpty()) {
      choice->source_checkpoint = defaults.source_checkpoint;
    }
    return choice;
  };
  prompts.ask_overlay_folder = [this](QWidget*) { return next_file_; };
  prompts.ask_save_checkpoint = [this](QWidget*) { return next_file_; };
  prompts.confirm_stop = [](QWidget*) { return true; };
  LivePrompts live_prompts;
  live_prompts.show_error = show_error;
  live_prompts.ask_checkpoint = [this](QWidget*) { return next_file_; };
  live_ = new LiveController(window_.get(), LiveOptions{}, live_prompts);
  train_ = new TrainController(window_.get(), options, prompts);
  ConnectTrainingToLive(train_, live_);
  window_->resize(1200, 800);
  window_->show();
  QVERIFY(window_->OpenWorld(WorldPath("simple")));
}

bool TrainActionsTest::TrainTiny(const QString& folder, int64_t steps, const QString& algo) {
  TrainSetup setup;
  setup.algo = algo;
  setup.total_steps = steps;
  setup.run_folder = folder;
  setup.world_path = window_->document()->file_path();
  next_setup_ = setup;
  QSignalSpy finished(train_, &TrainController::TrainingFinished);
  window_->findChild<QAction*>("action_train")->trigger();
  if (!train_->running()) return false;
  if (!finished.wait(180000)) return false;
  return finished.at(0).at(2).toString().isEmpty();
}

void TrainActionsTest::trainDialogValuesReachTheRun() {
  // the dialog itself: fill its fields as a user would and accept
  TrainDialog dialog(TrainSetup{}, window_->document()->file_path(), window_.get());
  QCOMPARE(dialog.findChild<QLineEdit*>("world")->text(), window_->document()->file_path());
  QVERIFY(dialog.findChild<QComboBox*>("algo")->findText("ppo") >= 0);
  dialog.findChild<QComboBox*>("algo")->setCurrentText("ppo");
  dialog.findChild<QLineEdit*>("steps")->setText("32");
  dialog.findChild<QSpinBox*>("seed")->setValue(5);
  dialog.findChild<QComboBox*>("observation")->setCurrentText("RGB-D");
  dialog.findChild<QCheckBox*>("state")->setChecked(true);
  dialog.findChild<QDoubleSpinBox*>("camera_fov")->setValue(87.0);
  auto* range_history = dialog.findChild<QSpinBox*>("range_history");
  QVERIFY(!range_history->isEnabled());  // a history of no sectors would change nothing
  dialog.findChild<QSpinBox*>("range_sectors")->setValue(8);
  QVERIFY(range_history->isEnabled());
  range_history->setValue(2);
  dialog.accept();  // no run folder yet: refused, with the reason in the dialog
  QVERIFY(dialog.result() != QDialog::Accepted);
  QVERIFY2(dialog.error().contains("run folder"), qPrintable(dialog.error()));
  const QString run = folder_->filePath("dialog-run");
  dialog.findChild<QLineEdit*>("run_folder")->setText(run);
  dialog.accept();
  QCOMPARE(dialog.result(), int(QDialog::Accepted));

  next_setup_ = dialog.setup();
  QSignalSpy finished(train_, &TrainController::TrainingFinished);
  window_->findChild<QAction*>("action_train")->trigger();
  QVERIFY(train_->running());
  QVERIFY(finished.wait(180000));
  QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));

  // what the worker trained: its run.json and checkpoint
  const std::filesystem::path dir = run.toStdString();
  const rl::ExplorationRun stored = rl::LoadExplorationRun(dir);
  QCOMPARE(stored.trainer.network.algo, rl::Algo::kPpo);
  QCOMPARE(stored.trainer.total_steps, int64_t{32});
  QCOMPARE(stored.trainer.seed, uint64_t{5});
  QVERIFY(stored.env.use_depth);
  QVERIFY(stored.env.include_state);
  QCOMPARE(stored.env.camera.horizontal_fov_deg, 87.0);
  QCOMPARE(stored.env.range_sectors, 8);
  QCOMPARE(stored.env.range_history, 2);
  QCOMPARE(QString::fromStdString(stored.world_path), window_->document()->file_path());
  const rl::Checkpoint checkpoint = rl::LoadCheckpoint(dir / "checkpoint.ckpt");
  QCOMPARE(checkpoint.env_channels, 4);
  QCOMPARE(checkpoint.input.state_size, 2 + 2 * 8);  // (v, ω) and the 8 sectors of 2 scans
  QCOMPARE(checkpoint.options.network.algo, rl::Algo::kPpo);
  // the reward plots got the run's episodes: return / length per episode
  const auto& returns = train_->return_plot()->series().at(0).points;
  const auto& rewards = train_->reward_plot()->series().at(0).points;
  QVERIFY(!returns.empty());
  QCOMPARE(rewards.size(), returns.size());
  const std::vector<EpisodeRow> rows = ReadEpisodesCsv(dir / "episodes.csv");
  QCOMPARE(rows.size(), returns.size());
  double csv_sum = 0.0, plotted_sum = 0.0;
  for (const EpisodeRow& row : rows) csv_sum += row.episode_return / row.length;
  for (const QPointF& p : rewards) plotted_sum += p.y();
  QVERIFY(std::abs(csv_sum - plotted_sum) < 1e-3);
  // env 0's live trace: 16 steps of one rollout
  QCOMPARE(train_->live_plot()->series().at(0).points.size(), size_t{16});
  // the learner's trace: the one update's 2 minibatches at x = 0.5 and 1, whose mean is the
  // update's point
  const auto& update_loss = train_->loss_plot()->series().at(0).points;
  const auto& minibatch_loss = train_->loss_plot()->series().at(4).points;
  QCOMPARE(update_loss.size(), size_t{1});
  QCOMPARE(minibatch_loss.size(), size_t{2});
  QCOMPARE(minibatch_loss[0].x(), 0.5);
  QCOMPARE(minibatch_loss[1].x(), 1.0);
  QVERIFY(std::abs((minibatch_loss[0].y() + minibatch_loss[1].y()) / 2 - update_loss[0].y()) <
          1e-6);
  QCOMPARE(train_->loss_plot()->series().at(5).points.size(), size_t{2});

  // remembered for the next time the dialog opens
  const TrainSetup remembered = TrainSetup::Load(window_->settings());
  QCOMPARE(remembered.algo, QString("ppo"));
  QCOMPARE(remembered.total_steps, qint64{32});
  QCOMPARE(remembered.seed, quint64{5});
  QVERIFY(remembered.use_depth && remembered.include_state);
  QCOMPARE(remembered.camera_fov_deg, 87.0);
  QCOMPARE(remembered.range_sectors, 8);
  QCOMPARE(remembered.range_history, 2);
  QCOMPARE(remembered.run_folder, run);
}

void TrainActionsTest::settingsDialogValidatesLikeTheCli() {
  rl::TrainerOptions chosen;
  {
    // the dialog is the window's child: gone before the window is
    TrainerSettingsDialog dialog(train_->trainer_options(), window_.get());
    QCOMPARE(dialog.int_field("num_envs")->value(), 2);
    dialog.int_field("minibatch_size")->setValue(0);
    dialog.accept();
    QVERIFY(dialog.result() != QDialog::Accepted);
    QVERIFY2(dialog.error().contains("minibatch_size"), qPrintable(dialog.error()));
    QVERIFY(dialog.findChild<QLabel*>("dialog_error")->isVisibleTo(&dialog));
    dialog.int_field("minibatch_size")->setValue(16);
    dialog.double_field("gamma")->setValue(1.5);
    dialog.accept();
    QVERIFY(dialog.result() != QDialog::Accepted);
    QVERIFY2(dialog.error().contains("gamma"), qPrintable(dialog.error()));
    dialog.double_field("gamma")->setValue(0.97);
    dialog.double_field("learning_rate")->setValue(0.001);
    dialog.int_field("epochs")->setValue(3);
    dialog.int_field("learning_rate_warmup_updates")->setValue(-2);
    dialog.accept();
    QVERIFY(dialog.result() != QDialog::Accepted);
    QVERIFY2(dialog.error().contains("learning_rate_warmup_updates"), qPrintable(dialog.error()));
    dialog.int_field("learning_rate_warmup_updates")->setValue(100);
    dialog.double_field("source_weight")->setValue(1.5);
    dialog.accept();
    QVERIFY(dialog.result() != QDialog::Accepted);
    QVERIFY2(dialog.error().contains("source_weight"), qPrintable(dialog.error()));
    dialog.double_field("source_weight")->setValue(0.8);
    dialog.int_field("critic_warmup_updates")->setValue(-4);
    dialog.accept();
    QVERIFY(dialog.result() != QDialog::Accepted);
    QVERIFY2(dialog.error().contains("critic_warmup_updates"), qPrintable(dialog.error()));
    dialog.int_field("critic_warmup_updates")->setValue(25);
    dialog.findChild<QCheckBox*>("reset_log_std")->setChecked(true);
    // a fresh tensor is named as the transfer report lists it, "net." first
    auto* fresh = dialog.findChild<QLineEdit*>("fresh_tensors");
    fresh->setText(QStringLiteral("net.actor.4, actor.2"));
    dialog.accept();
    QVERIFY(dialog.result() != QDialog::Accepted);
    QVERIFY2(dialog.error().contains("transfer.fresh_tensors[1]"), qPrintable(dialog.error()));
    fresh->setText(QStringLiteral("net.actor.4, , net.critic.4"));
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    QVERIFY(dialog.error().isEmpty());

    chosen = dialog.options();
  }
  QVERIFY(train_->SetTrainerOptions(chosen));
  QCOMPARE(train_->trainer_options().ppo.gamma, 0.97);
  QCOMPARE(train_->trainer_options().ppo.learning_rate, 0.001);
  // remembered: a new window with the same settings file starts from them
  window_.reset();
  MakeWindow();
  QCOMPARE(train_->trainer_options().ppo.gamma, 0.97);
  QCOMPARE(train_->trainer_options().ppo.epochs, 3);
  QCOMPARE(train_->trainer_options().ppo.learning_rate_warmup_updates, 100);
  QCOMPARE(train_->trainer_options().transfer.source_weight, 0.8);
  QCOMPARE(train_->trainer_options().transfer.critic_warmup_updates, 25);
  QVERIFY(train_->trainer_options().transfer.reset_log_std);
  QCOMPARE(train_->trainer_options().transfer.fresh_tensors,
           (std::vector<std::string>{"net.actor.4", "net.critic.4"}));

  // the fresh-only first stage: refused beside the critic warm-up, then taken without it
  {
    TrainerSettingsDialog third(train_->trainer_options());
    third.int_field("fresh_only_updates")->setValue(40);
    third.accept();
    QVERIFY(third.result() != QDialog::Accepted);
    QVERIFY2(third.error().contains("not together with transfer.critic_warmup_updates"),
             qPrintable(third.error()));
    third.int_field("critic_warmup_updates")->setValue(0);
    third.accept();
    QCOMPARE(third.result(), int(QDialog::Accepted));
    QCOMPARE(third.options().transfer.fresh_only_updates, 40);
    QCOMPARE(third.options().transfer.critic_warmup_updates, 0);
  }

  // the moving average's decay: 1 is refused with the trainer's message, 0.99 taken
  {
    TrainerSettingsDialog fourth(train_->trainer_options());
    fourth.double_field("ema_decay")->setValue(1.0);
    fourth.accept();
    QVERIFY(fourth.result() != QDialog::Accepted);
    QVERIFY2(fourth.error().contains("ppo.ema_decay"), qPrintable(fourth.error()));
    fourth.double_field("ema_decay")->setValue(0.99);
    fourth.accept();
    QCOMPARE(fourth.result(), int(QDialog::Accepted));
    QCOMPARE(fourth.options().ppo.ema_decay, 0.99);
  }

  // a config file (as asl train --config) with an unknown key: refused with the CLI's message
  const QString config = folder_->filePath("bad.json");
  WriteText(config, R"({"ppo": {"gama": 0.9}})");
  TrainerSettingsDialog second(train_->trainer_options());
  QVERIFY(!second.ImportConfig(config));
  QVERIFY2(second.error().contains("gama"), qPrintable(second.error()));
  QCOMPARE(second.double_field("gamma")->value(), 0.97);  // the form is unchanged
}

void TrainActionsTest::fineTuneFromATinySourceRunCopiesTensors() {
  // a source run on simple.json, then the complex world as target
  const QString source_run = folder_->filePath("source");
  QVERIFY(TrainTiny(source_run, 32));
  const QString source = source_run + "/checkpoint.ckpt";
  QCOMPARE(train_->DefaultFineTuneSource(), QString());  // the only run is on this world
  QVERIFY(window_->OpenWorld(WorldPath("complex")));
  QCOMPARE(QFileInfo(train_->DefaultFineTuneSource()).canonicalFilePath(),
           QFileInfo(source).canonicalFilePath());

  next_finetune_ = FineTuneChoice{
      .source_checkpoint = QString(), .total_steps = 32, .run_folder = folder_->filePath("target")};
  QSignalSpy started(train_, &TrainController::TrainingStarted);
  QSignalSpy finished(train_, &TrainController::TrainingFinished);
  window_->findChild<QAction*>("action_finetune")->trigger();
  QVERIFY(train_->running());
  QVERIFY(finished.wait(180000));
  QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
  QCOMPARE(started.size(), 1);
  const int copied = started.at(0).at(0).toInt();
  QVERIFY2(copied > 0, qPrintable(QString::number(copied)));
  QCOMPARE(started.at(0).at(1).toInt(), 0);  // same network: nothing left as initialised
  const std::filesystem::path target = folder_->filePath("target").toStdString();
  const rl::ExplorationRun stored = rl::LoadExplorationRun(target);
  QCOMPARE(QFileInfo(QString::fromStdString(stored.trainer.transfer.source_checkpoint))
               .canonicalFilePath(),
           QFileInfo(source).canonicalFilePath());
  QVERIFY(QString::fromStdString(stored.world_path).endsWith("complex.json"));
  // reward points reached the plots
  QVERIFY(!train_->return_plot()->series().at(0).points.empty());
  QVERIFY(!train_->reward_plot()->series().at(0).points.empty());
  // the finished runs remember both; the newest on another world than complex is the source
  const std::vector<FinishedRun> runs = train_->FinishedRuns();
  QCOMPARE(runs.size(), size_t{2});
  QVERIFY(runs.front().world.endsWith("complex.json"));
  QVERIFY(runs.back().world.endsWith("simple.json"));
  // fine-tuning from a file that is not a checkpoint: an error naming it, nothing runs
  const QString junk = folder_->filePath("junk.ckpt");
  WriteText(junk, "not a checkpoint");
  QVERIFY(!train_->StartFineTune(
      {.source_checkpoint = junk, .total_steps = 32, .run_folder = folder_->filePath("never")}));
  QVERIFY(!train_->running());
  QCOMPARE(errors_.size(), 1);
  QVERIFY2(errors_.front().contains("junk.ckpt"), qPrintable(errors_.front()));
}

void TrainActionsTest::overlayDrawsARunsEpisodesCsv() {
  const QString run = folder_->filePath("other-run");
  QVERIFY(QDir().mkpath(run));
  WriteText(run + "/episodes.csv",
            "episode,env_steps,update,env,return,length,collision,truncated,mean_v_mps,"
            "mean_abs_omega_radps\n"
            "0,8,0,0,2.0,8,0,1,0.3,0.1\n"
            "1,16,0,1,4.0,8,0,1,0.3,0.1\n"
            "2,20,0,0,-1.0,4,1,0,0.2,0.2\n");
  next_file_ = run;
  window_->findChild<QAction*>("action_overlay_run")->trigger();
  QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
  const auto& returns = train_->return_plot()->series();
  QCOMPARE(returns.size(), size_t{3});
  QVERIFY(returns.back().name.startsWith("other-run"));
  const std::vector<QPointF>& overlay = returns.back().points;
  QCOMPARE(overlay.size(), size_t{3});
  // the moving average (window 20 > 3 episodes: the running mean) of the file's returns
  QCOMPARE(overlay[0], QPointF(1, 2.0));
  QCOMPARE(overlay[1], QPointF(2, 3.0));
  QVERIFY(std::abs(overlay[2].y() - 5.0 / 3.0) < 1e-12);
  const std::vector<QPointF>& rewards = train_->reward_plot()->series().back().points;
  QCOMPARE(rewards.size(), size_t{3});
  QVERIFY(std::abs(rewards[2].y() - (0.25 + 0.5 - 0.25) / 3.0) < 1e-12);

  // the overlay stays when a run starts (ClearPoints keeps it)
  QVERIFY(TrainTiny(folder_->filePath("live"), 32));
  QCOMPARE(train_->return_plot()->series().back().points.size(), size_t{3});

  // a malformed row: the error names the file and the line, the plots keep the old overlay
  WriteText(run + "/episodes.csv",
            "episode,env_steps,update,env,return,length,collision,truncated,mean_v_mps,"
            "mean_abs_omega_radps\n"
            "0,8,0,0,x,8,0,1,0.3,0.1\n"
            "1,16,0,1,4.0,8,0,1,0.3,0.1\n");
  QVERIFY(!train_->OverlayRun(run));
  QCOMPARE(errors_.size(), 1);
  QVERIFY2(errors_.front().contains("episodes.csv: line 2"), qPrintable(errors_.front()));
  QCOMPARE(train_->return_plot()->series().back().points.size(), size_t{3});
}

void TrainActionsTest::saveAndLoadCheckpoint() {
  // nothing trained yet: Save explains
  next_file_ = folder_->filePath("saved.ckpt");
  window_->findChild<QAction*>("action_save_checkpoint")->trigger();
  QCOMPARE(errors_.size(), 1);
  QVERIFY(!QFileInfo::exists(next_file_));
  errors_.clear();

  const QString run = folder_->filePath("run");
  QVERIFY(TrainTiny(run, 32));
  const QString checkpoint = run + "/checkpoint.ckpt";
  // the finished run became the policy of Run Active SLAM
  QCOMPARE(live_->policy_path(), checkpoint);
  QVERIFY(window_->findChild<QLabel*>("policy_label")->text().contains("checkpoint.ckpt"));
  // and it runs in the env it was trained in, which its checkpoint records
  QVERIFY(window_->findChild<QLabel*>("policy_label")
              ->toolTip()
              .contains("runs in the env its checkpoint records"));

  window_->findChild<QAction*>("action_save_checkpoint")->trigger();
  QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
  QCOMPARE(ReadFile(next_file_.toStdString()), ReadFile(checkpoint.toStdString()));

  // Load: a corrupt file shows the error naming it and keeps the policy
  const QString corrupt = folder_->filePath("corrupt.ckpt");
  std::string bytes = ReadFile(checkpoint.toStdString());
  bytes.resize(bytes.size() / 2);
  WriteFileAtomically(corrupt.toStdString(), bytes);
  next_file_ = corrupt;
  window_->findChild<QAction*>("action_load_checkpoint")->trigger();
  QCOMPARE(errors_.size(), 1);
  QVERIFY2(errors_.front().contains("corrupt.ckpt"), qPrintable(errors_.front()));
  QCOMPARE(live_->policy_path(), checkpoint);
  // Load the saved copy: it becomes the policy, and Run Active SLAM starts with it
  next_file_ = folder_->filePath("saved.ckpt");
  window_->findChild<QAction*>("action_load_checkpoint")->trigger();
  QCOMPARE(errors_.size(), 1);
  QCOMPARE(live_->policy_path(), next_file_);
  window_->findChild<QAction*>("action_run_active_slam")->trigger();
  QVERIFY2(errors_.size() == 1, qPrintable(errors_.join("\n")));
  QVERIFY(live_->running());
  QVERIFY(window_->findChild<QProgressBar*>("session_progress")->isVisible());
  QTRY_VERIFY_WITH_TIMEOUT(live_->latest_frame() != nullptr && live_->latest_frame()->time_s > 0.5,
                           60000);
  QVERIFY(window_->findChild<QProgressBar*>("session_progress")->value() > 0);
  live_->StopSession();
}

}  // namespace asl::app

QTEST_MAIN(asl::app::TrainActionsTest)
#include "train_actions_test.moc"
