// Run ▸ Train with a tiny budget: the training runs on its worker thread, its real episodes
// and updates reach the plots (the same numbers as the run's episodes.csv), a checkpoint with
// the run's env in it is written at the end and on stop, and closing the window while
// training asks first.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/gui/main_window.h"
#include "app/gui/plots/plot_widget.h"
#include "app/gui/train_controller.h"
#include "rl/checkpoint.h"
#include "rl/exploration_run.h"

#include "test_support.h"

namespace asl::app {

using testing::FakePrompts;
using testing::WorldPath;

namespace {

// The `return` column of a run's episodes.csv, in file order.
std::vector<double> ReturnsInCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header: episode,env_steps,update,env,return,...
  std::vector<double> returns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int column = 0; column <= 4; ++column) std::getline(row, cell, ',');
    returns.push_back(std::stod(cell));
  }
  return returns;
}

}  // namespace

class TrainTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void tinyBudgetDeliversTheRunsNumbersToThePlots();
  void stopSavesACheckpoint();
  void closingWhileTrainingAsksThenStops();

 private:
  void MakeWindow(int64_t total_steps);

  std::unique_ptr<QTemporaryDir> folder_;
  FakePrompts::Record record_;
  UserPrompts::SaveChoice save_choice_ = UserPrompts::SaveChoice::kDiscard;
  QString open_path_;
  QString save_path_;
  QStringList errors_;
  int stop_questions_ = 0;
  bool confirm_stop_ = true;
  std::unique_ptr<MainWindow> window_;
  TrainController* train_ = nullptr;
};

void TrainTest::init() {
  folder_ = std::make_unique<QTemporaryDir>();
  errors_.clear();
  stop_questions_ = 0;
  confirm_stop_ = true;
}

void TrainTest::cleanup() {
  window_.reset();
  train_ = nullptr;
}

void TrainTest::MakeWindow(int64_t total_steps) {
  window_ = std::make_unique<MainWindow>(
      MainWindowOptions{.settings_path = folder_->filePath("settings.ini"),
                        .restore_layout = false},
      std::make_unique<FakePrompts>(&record_, &save_choice_, &open_path_, &save_path_));
  TrainOptions options;
  // a tiny budget: 2 envs × 16-step rollouts, 8-step episodes, one thread per role
  options.env.max_steps = 8;
  options.trainer.total_steps = total_steps;
  options.trainer.num_envs = 2;
  options.trainer.actor_threads = 1;
  options.trainer.learner_threads = 1;
  options.trainer.ppo.rollout_length = 16;
  options.trainer.ppo.minibatch_size = 16;
  options.trainer.ppo.num_minibatches = 2;
  TrainPrompts prompts;
  prompts.show_error = [this](QWidget*, const QString& title, const QString& message) {
    errors_ << title + ": " + message;
  };
  prompts.confirm_stop = [this](QWidget*) {
    ++stop_questions_;
    return confirm_stop_;
  };
  train_ = new TrainController(window_.get(), options, prompts);
  window_->show();
  QVERIFY(window_->OpenWorld(WorldPath("simple")));
}

void TrainTest::tinyBudgetDeliversTheRunsNumbersToThePlots() {
  MakeWindow(64);
  const QString run = folder_->filePath("run");
  QSignalSpy finished(train_, &TrainController::TrainingFinished);
  QVERIFY(train_->StartTraining(run));
  QVERIFY(train_->running());
  QVERIFY(finished.wait(180000));
  QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
  QCOMPARE(finished.at(0).at(2).toString(), QString());
  QVERIFY(!train_->running());
  const std::filesystem::path dir = run.toStdString();
  QVERIFY(std::filesystem::exists(dir / "checkpoint.ckpt"));
  QCOMPARE(train_->last_checkpoint(), QString::fromStdString((dir / "checkpoint.ckpt").string()));
  // the checkpoint records the run's env (through the live trace's wrapper of env 0), so that
  // it acts in that env away from its run.json too
  QCOMPARE(QString::fromStdString(rl::LoadCheckpoint(dir / "checkpoint.ckpt").env.dump()),
           QString::fromStdString(rl::EnvOptionsToJson(rl::LoadExplorationRun(dir).env).dump()));

  // every episode of the run is a point, with the return the trainer wrote
  const std::vector<double> returns = ReturnsInCsv(dir / "episodes.csv");
  QVERIFY(returns.size() >= 4);  // 64 steps in 8-step episodes (fewer when one collides early)
  const std::vector<QPointF>& points = train_->return_plot()->series().at(0).points;
  QCOMPARE(points.size(), returns.size());
  std::vector<double> plotted;
  for (const QPointF& p : points) plotted.push_back(p.y());
  std::vector<double> sorted_csv = returns;
  std::sort(sorted_csv.begin(), sorted_csv.end());
  std::sort(plotted.begin(), plotted.end());
  for (size_t i = 0; i < returns.size(); ++i) QVERIFY(std::abs(plotted[i] - sorted_csv[i]) < 1e-3);
  // the moving average of the first point is the point itself
  const std::vector<QPointF>& average = train_->return_plot()->series().at(1).points;
  QCOMPARE(average.size(), points.size());
  QVERIFY(std::abs(average.front().y() - points.front().y()) < 1e-12);
  // two updates (64 steps / 32 per rollout): losses, entropy and ε per update
  for (int s = 0; s < 4; ++s) {
    QCOMPARE(train_->loss_plot()->series().at(static_cast<size_t>(s)).points.size(), size_t{2});
  }
  QVERIFY(train_->loss_plot()->series().at(3).points.front().y() > 0.0);  // ε
}

void TrainTest::stopSavesACheckpoint() {
  MakeWindow(1'000'000);
  const QString run = folder_->filePath("run");
  QVERIFY(train_->StartTraining(run));
  // wait for the first update, then stop
  QTRY_VERIFY_WITH_TIMEOUT(!train_->loss_plot()->series().at(0).points.empty(), 180000);
  QSignalSpy finished(train_, &TrainController::TrainingFinished);
  train_->StopTraining();
  QVERIFY(!train_->running());
  QCOMPARE(finished.size(), 1);
  QCOMPARE(finished.at(0).at(1).toBool(), true);  // stopped
  QVERIFY(std::filesystem::exists(std::filesystem::path(run.toStdString()) / "checkpoint.ckpt"));
}

void TrainTest::closingWhileTrainingAsksThenStops() {
  MakeWindow(1'000'000);
  QVERIFY(train_->StartTraining(folder_->filePath("run")));
  confirm_stop_ = false;
  QVERIFY(!window_->close());  // "keep training": the window stays
  QCOMPARE(stop_questions_, 1);
  QVERIFY(train_->running());
  confirm_stop_ = true;
  QVERIFY(window_->close());
  QCOMPARE(stop_questions_, 2);
  QVERIFY(!train_->running());
}

}  // namespace asl::app

QTEST_MAIN(asl::app::TrainTest)
#include "train_test.moc"
