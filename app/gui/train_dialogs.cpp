#include "app/gui/train_dialogs.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_reader.h"
#include "rl/exploration_run.h"

namespace asl::app {
namespace {

constexpr const char* kSetupGroup = "train_dialog";
constexpr const char* kTrainerOptionsKey = "train_settings/trainer_options_json";

// A line edit with a "Browse…" button that asks for a file or a folder.
QWidget* WithBrowse(QLineEdit* edit, bool folder, const QString& title) {
  auto* row = new QWidget;
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(edit, 1);
  auto* browse = new QPushButton(QStringLiteral("Browse…"));
  layout->addWidget(browse);
  QObject::connect(browse, &QPushButton::clicked, edit, [edit, folder, title] {
    const QString chosen =
        folder ? QFileDialog::getExistingDirectory(edit, title, edit->text())
               : QFileDialog::getOpenFileName(edit, title, edit->text(),
                                              QStringLiteral("Worlds (*.json);;All (*)"));
    if (!chosen.isEmpty()) edit->setText(chosen);
  });
  return row;
}

QLabel* ErrorLabel() {
  auto* label = new QLabel;
  label->setObjectName("dialog_error");
  label->setWordWrap(true);
  label->setStyleSheet(QStringLiteral("color: #b00020"));
  label->setVisible(false);
  return label;
}

void ShowError(QLabel* label, const QString& message) {
  label->setText(message);
  label->setVisible(!message.isEmpty());
}

}  // namespace

// ---- TrainSetup ----------------------------------------------------------------------------

TrainSetup TrainSetup::Load(QSettings& settings) {
  TrainSetup setup;
  settings.beginGroup(kSetupGroup);
  setup.algo = settings.value("algo", setup.algo).toString();
  setup.total_steps = settings.value("total_steps", setup.total_steps).toLongLong();
  setup.world_path = settings.value("world_path", setup.world_path).toString();
  setup.seed = settings.value("seed", setup.seed).toULongLong();
  setup.use_depth = settings.value("use_depth", setup.use_depth).toBool();
  setup.include_state = settings.value("include_state", setup.include_state).toBool();
  setup.camera_fov_deg = settings.value("camera_fov_deg", setup.camera_fov_deg).toDouble();
  setup.range_sectors = settings.value("range_sectors", setup.range_sectors).toInt();
  setup.range_history = settings.value("range_history", setup.range_history).toInt();
  setup.run_folder = settings.value("run_folder", setup.run_folder).toString();
  settings.endGroup();
  if (setup.range_sectors < 0 || setup.range_sectors > rl::kMaxRangeSectors) {
    setup.range_sectors = TrainSetup{}.range_sectors;
  }
  if (setup.range_history < 1 || setup.range_history > rl::kMaxRangeHistory) {
    setup.range_history = TrainSetup{}.range_history;
  }
  if (!AvailableAlgorithms().contains(setup.algo)) setup.algo = TrainSetup{}.algo;
  if (setup.total_steps <= 0) setup.total_steps = TrainSetup{}.total_steps;
  if (!(setup.camera_fov_deg >= rl::kMinCameraFovDeg &&
        setup.camera_fov_deg <= rl::kMaxCameraFovDeg)) {
    setup.camera_fov_deg = TrainSetup{}.camera_fov_deg;
  }
  return setup;
}

void TrainSetup::Save(QSettings& settings) const {
  settings.beginGroup(kSetupGroup);
  settings.setValue("algo", algo);
  settings.setValue("total_steps", total_steps);
  settings.setValue("world_path", world_path);
  settings.setValue("seed", seed);
  settings.setValue("use_depth", use_depth);
  settings.setValue("include_state", include_state);
  settings.setValue("camera_fov_deg", camera_fov_deg);
  settings.setValue("range_sectors", range_sectors);
  settings.setValue("range_history", range_history);
  settings.setValue("run_folder", run_folder);
  settings.endGroup();
}

QStringList AvailableAlgorithms() {
  QStringList names;
  for (const char* name : {"rppo", "ppo", "conv", "d3qn"}) {
    try {
      rl::ParseAlgo(name);
      names << QString::fromLatin1(name);
    } catch (const std::exception&) {
      // not (yet) an algorithm of rl/: not offered
    }
  }
  return names;
}

// ---- TrainDialog ---------------------------------------------------------------------------

TrainDialog::TrainDialog(const TrainSetup& setup, const QString& current_world, QWidget* parent)
    : QDialog(parent), current_world_(current_world) {
  setWindowTitle(QStringLiteral("Train from scratch"));
  setObjectName("train_dialog");
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  layout->addLayout(form);

  algo_ = new QComboBox;
  algo_->setObjectName("algo");
  algo_->addItems(AvailableAlgorithms());
  algo_->setToolTip(
      QStringLiteral("rppo: PPO with the relational block; ppo: without it; conv: "
                     "RPPO with a conventional 3×3 conv"));
  form->addRow(QStringLiteral("&Algorithm"), algo_);
  steps_ = new QLineEdit;
  steps_->setObjectName("steps");
  steps_->setToolTip(QStringLiteral("Environment steps summed over the envs (e.g. 500000)"));
  form->addRow(QStringLiteral("&Steps"), steps_);
  world_ = new QLineEdit;
  world_->setObjectName("world");
  world_->setPlaceholderText(QStringLiteral("the world being edited"));
  form->addRow(QStringLiteral("&World"), WithBrowse(world_, false, QStringLiteral("World")));
  seed_ = new QSpinBox;
  seed_->setObjectName("seed");
  seed_->setRange(0, std::numeric_limits<int>::max());
  form->addRow(QStringLiteral("S&eed"), seed_);
  observation_ = new QComboBox;
  observation_->setObjectName("observation");
  observation_->addItems({QStringLiteral("RGB"), QStringLiteral("RGB-D")});
  form->addRow(QStringLiteral("&Observation"), observation_);
  state_ = new QCheckBox(QStringLiteral("the last (v, ω) as a state vector"));
  state_->setObjectName("state");
  form->addRow(QStringLiteral("S&tate"), state_);
  camera_fov_ = new QDoubleSpinBox;
  camera_fov_->setObjectName("camera_fov");
  camera_fov_->setRange(rl::kMinCameraFovDeg, rl::kMaxCameraFovDeg);
  camera_fov_->setDecimals(1);
  camera_fov_->setSuffix(QStringLiteral("°"));
  camera_fov_->setToolTip(
      QStringLiteral("The camera's horizontal field of view: 57° is the Kinect's; a wider view "
                     "sees obstacles coming from the side (the vertical stays 43°)"));
  form->addRow(QStringLiteral("&Camera field of view"), camera_fov_);
  range_sectors_ = new QSpinBox;
  range_sectors_->setObjectName("range_sectors");
  range_sectors_->setRange(0, rl::kMaxRangeSectors);
  range_sectors_->setSpecialValueText(QStringLiteral("none (the camera only)"));
  range_sectors_->setToolTip(
      QStringLiteral("Beyond the paper: the lidar's nearest range in each of this many sectors "
                     "around the robot joins the state vector, so the policy also senses what "
                     "is beside and behind it (e.g. 16)"));
  form->addRow(QStringLiteral("&Lidar sectors"), range_sectors_);
  range_history_ = new QSpinBox;
  range_history_->setObjectName("range_history");
  range_history_->setRange(1, rl::kMaxRangeHistory);
  range_history_->setSuffix(QStringLiteral(" scans"));
  range_history_->setSpecialValueText(QStringLiteral("the last scan"));
  range_history_->setToolTip(
      QStringLiteral("The sectors of this many scans, newest first, so that the policy can tell "
                     "which way an obstacle moves (e.g. 3); needs lidar sectors"));
  form->addRow(QStringLiteral("Lidar &history"), range_history_);
  // a history is of sectors: without them it would change nothing
  connect(range_sectors_, &QSpinBox::valueChanged, range_history_,
          [this](int sectors) { range_history_->setEnabled(sectors > 0); });
  run_folder_ = new QLineEdit;
  run_folder_->setObjectName("run_folder");
  run_folder_->setPlaceholderText(QStringLiteral("e.g. runs/simple-rppo"));
  form->addRow(QStringLiteral("&Run folder"),
               WithBrowse(run_folder_, true, QStringLiteral("Train into run folder")));
  error_ = ErrorLabel();
  layout->addWidget(error_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(QStringLiteral("Train"));
  connect(buttons, &QDialogButtonBox::accepted, this, &TrainDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &TrainDialog::reject);
  layout->addWidget(buttons);
  SetSetup(setup);
}

void TrainDialog::SetSetup(const TrainSetup& setup) {
  const int algo = algo_->findText(setup.algo);
  algo_->setCurrentIndex(algo >= 0 ? algo : 0);
  steps_->setText(QString::number(setup.total_steps));
  // "default the current one": a remembered world other than the open one is not carried over
  world_->setText(current_world_);
  seed_->setValue(static_cast<int>(std::min<quint64>(setup.seed, std::numeric_limits<int>::max())));
  observation_->setCurrentIndex(setup.use_depth ? 1 : 0);
  state_->setChecked(setup.include_state);
  camera_fov_->setValue(setup.camera_fov_deg);
  range_sectors_->setValue(setup.range_sectors);
  range_history_->setValue(setup.range_history);
  range_history_->setEnabled(setup.range_sectors > 0);
  run_folder_->setText(setup.run_folder);
}

TrainSetup TrainDialog::setup() const {
  TrainSetup setup;
  setup.algo = algo_->currentText();
  setup.total_steps = steps_->text().trimmed().toLongLong();
  setup.world_path = world_->text().trimmed();
  setup.seed = static_cast<quint64>(seed_->value());
  setup.use_depth = observation_->currentIndex() == 1;
  setup.include_state = state_->isChecked();
  setup.camera_fov_deg = camera_fov_->value();
  setup.range_sectors = range_sectors_->value();
  setup.range_history = setup.range_sectors > 0 ? range_history_->value() : 1;
  setup.run_folder = run_folder_->text().trimmed();
  return setup;
}

QString TrainDialog::error() const { return error_->isHidden() ? QString() : error_->text(); }

void TrainDialog::accept() {
  const TrainSetup values = setup();
  QString message;
  if (values.total_steps <= 0) {
    message = QStringLiteral("Steps must be a whole number > 0 (e.g. 500000).");
  } else if (values.run_folder.isEmpty()) {
    message = QStringLiteral(
        "Choose a run folder (run.json, the checkpoint and the CSVs go "
        "there).");
  } else if (!values.world_path.isEmpty() && values.world_path != current_world_ &&
             !QFileInfo(values.world_path).isFile()) {
    message = QStringLiteral(
                  "%1: no such world file; choose one, or leave the field empty to "
                  "train on the world being edited.")
                  .arg(values.world_path);
  }
  ShowError(error_, message);
  if (message.isEmpty()) QDialog::accept();
}

// ---- TrainerSettingsDialog -----------------------------------------------------------------

TrainerSettingsDialog::TrainerSettingsDialog(const rl::TrainerOptions& options, QWidget* parent)
    : QDialog(parent), base_(options) {
  setWindowTitle(QStringLiteral("Training settings"));
  setObjectName("trainer_settings_dialog");
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  layout->addLayout(form);
  const auto row = [form](const QString& label, QWidget* field, const QString& tip) {
    field->setToolTip(tip);
    form->addRow(label, field);
  };
  row(QStringLiteral("Learning rate (start)"), AddDouble("learning_rate", 6),
      QStringLiteral("Adam step size at the start; decays linearly"));
  row(QStringLiteral("Learning rate (end)"), AddDouble("learning_rate_final", 6),
      QStringLiteral("Adam step size at total_steps"));
  row(QStringLiteral("Learning-rate warm-up (updates)"), AddInt("learning_rate_warmup_updates"),
      QStringLiteral("the step size rises linearly over the first N updates; 0: off (the paper). "
                     "For fine-tuning: a reset Adam's first steps rewrite a trained network"));
  row(QStringLiteral("Discount γ"), AddDouble("gamma", 4), QStringLiteral("usually 0.99"));
  row(QStringLiteral("GAE λ"), AddDouble("gae_lambda", 4), QStringLiteral("usually 0.95"));
  row(QStringLiteral("Clip ε (start)"), AddDouble("clip_epsilon", 4),
      QStringLiteral("the paper's decaying ε: value at the start"));
  row(QStringLiteral("Clip ε (end)"), AddDouble("clip_epsilon_final", 4),
      QStringLiteral("value at total_steps"));
  row(QStringLiteral("Entropy coefficient"), AddDouble("entropy_coef", 5),
      QStringLiteral("c₂, weight of the entropy bonus"));
  row(QStringLiteral("Action bound coefficient"), AddDouble("action_bound_coef", 4),
      QStringLiteral("penalty on action means beyond ±1; 0: off (the paper)"));
  row(QStringLiteral("Value coefficient"), AddDouble("value_coef", 4),
      QStringLiteral("c₁, weight of the value loss"));
  row(QStringLiteral("Max gradient norm"), AddDouble("max_grad_norm", 4),
      QStringLiteral("global clip; <= 0: none"));
  row(QStringLiteral("Moving average of the weights (decay)"), AddDouble("ema_decay", 4),
      QStringLiteral("keep θ̄ ← d·θ̄ + (1 − d)·θ after every update in the checkpoints, for asl "
                     "eval --ema (0.99: about the last 100 updates); 0: off"));
  row(QStringLiteral("Rollout length"), AddInt("rollout_length"),
      QStringLiteral("steps per env per update"));
  row(QStringLiteral("Minibatch size"), AddInt("minibatch_size"),
      QStringLiteral("samples per gradient step"));
  sampling_ = new QComboBox;
  sampling_->setObjectName("sampling");
  sampling_->addItems({QStringLiteral("with_replacement"), QStringLiteral("epochs")});
  row(QStringLiteral("Minibatch sampling"), sampling_,
      QStringLiteral("with_replacement: the paper's data batch processing; epochs: standard PPO"));
  row(QStringLiteral("Minibatches"), AddInt("num_minibatches"),
      QStringLiteral("gradient steps per update (with_replacement)"));
  row(QStringLiteral("Epochs"), AddInt("epochs"),
      QStringLiteral("passes over the rollout per update (epochs)"));
  row(QStringLiteral("Environments"), AddInt("num_envs"),
      QStringLiteral("envs stepped together, one simulator each"));
  row(QStringLiteral("Actor threads"), AddInt("actor_threads"),
      QStringLiteral("threads stepping the envs"));
  row(QStringLiteral("Learner threads"), AddInt("learner_threads"),
      QStringLiteral("torch threads during updates"));
  row(QStringLiteral("Checkpoint every (updates)"), AddInt("checkpoint_every_updates"),
      QStringLiteral("the checkpoint is also written at the end and on stop"));
  row(QStringLiteral("Fine-tune: freeze trunk (updates)"), AddInt("freeze_trunk_updates"),
      QStringLiteral("transfer warm-up: keep the conv trunk fixed for the first M updates"));
  row(QStringLiteral("Fine-tune: critic warm-up (updates)"), AddInt("critic_warmup_updates"),
      QStringLiteral("train only the critic for the first M updates; the policy stays as copied"));
  row(QStringLiteral("Fine-tune: weight of the source"), AddDouble("source_weight", 3),
      QStringLiteral("start from W·source + (1 − W)·fresh weights (shrink and perturb); 1: copy"));
  reset_log_std_ = new QCheckBox(QStringLiteral("start the action noise afresh"));
  reset_log_std_->setObjectName("reset_log_std");
  row(QStringLiteral("Fine-tune: log-std"), reset_log_std_,
      QStringLiteral("the policy's log-std starts at its initial value instead of the source's"));
  fresh_tensors_ = new QLineEdit;
  fresh_tensors_->setObjectName("fresh_tensors");
  fresh_tensors_->setPlaceholderText(QStringLiteral("e.g. net.actor.4"));
  row(QStringLiteral("Fine-tune: fresh tensors"), fresh_tensors_,
      QStringLiteral("modules, comma-separated, that keep their fresh initialisation instead of "
                     "the source's (net.actor.4: the actor's output layer)"));
  row(QStringLiteral("Fine-tune: fresh tensors only (updates)"), AddInt("fresh_only_updates"),
      QStringLiteral("train only the fresh tensors and the critic for the first M updates, then "
                     "everything (LP-FT)"));
  error_ = ErrorLabel();
  layout->addWidget(error_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel |
                                       QDialogButtonBox::RestoreDefaults);
  auto* import = buttons->addButton(QStringLiteral("Import config…"), QDialogButtonBox::ActionRole);
  connect(import, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, QStringLiteral("Trainer config (as asl train --config)"),
                                     QString(), QStringLiteral("JSON (*.json);;All (*)"));
    if (!path.isEmpty()) ImportConfig(path);
  });
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
          [this] { SetOptions(rl::TrainerOptions{}); });
  connect(buttons, &QDialogButtonBox::accepted, this, &TrainerSettingsDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &TrainerSettingsDialog::reject);
  layout->addWidget(buttons);
  SetOptions(options);
}

QDoubleSpinBox* TrainerSettingsDialog::AddDouble(const QString& name, int decimals) {
  auto* box = new QDoubleSpinBox(this);
  box->setObjectName(name);
  box->setDecimals(decimals);
  // wide open: the range check is rl::Validate's, with its message
  box->setRange(-1e6, 1e6);
  box->setSingleStep(std::pow(10.0, -std::min(decimals, 3)));
  return box;
}

QSpinBox* TrainerSettingsDialog::AddInt(const QString& name) {
  auto* box = new QSpinBox(this);
  box->setObjectName(name);
  box->setRange(-1'000'000, 1'000'000);
  return box;
}

QDoubleSpinBox* TrainerSettingsDialog::double_field(const QString& name) const {
  return findChild<QDoubleSpinBox*>(name);
}

QSpinBox* TrainerSettingsDialog::int_field(const QString& name) const {
  return findChild<QSpinBox*>(name);
}

void TrainerSettingsDialog::SetOptions(const rl::TrainerOptions& options) {
  base_ = options;
  const rl::PpoOptions& p = options.ppo;
  double_field("learning_rate")->setValue(p.learning_rate);
  double_field("learning_rate_final")->setValue(p.learning_rate_final);
  int_field("learning_rate_warmup_updates")->setValue(p.learning_rate_warmup_updates);
  double_field("gamma")->setValue(p.gamma);
  double_field("gae_lambda")->setValue(p.gae_lambda);
  double_field("clip_epsilon")->setValue(p.clip_epsilon);
  double_field("clip_epsilon_final")->setValue(p.clip_epsilon_final);
  double_field("entropy_coef")->setValue(p.entropy_coef);
  double_field("action_bound_coef")->setValue(p.action_bound_coef);
  double_field("value_coef")->setValue(p.value_coef);
  double_field("max_grad_norm")->setValue(p.max_grad_norm);
  double_field("ema_decay")->setValue(p.ema_decay);
  int_field("rollout_length")->setValue(p.rollout_length);
  int_field("minibatch_size")->setValue(p.minibatch_size);
  sampling_->setCurrentText(QString::fromStdString(rl::ToString(p.sampling)));
  int_field("num_minibatches")->setValue(p.num_minibatches);
  int_field("epochs")->setValue(p.epochs);
  int_field("num_envs")->setValue(options.num_envs);
  int_field("actor_threads")->setValue(options.actor_threads);
  int_field("learner_threads")->setValue(options.learner_threads);
  int_field("checkpoint_every_updates")->setValue(options.checkpoint_every_updates);
  int_field("freeze_trunk_updates")->setValue(options.transfer.freeze_trunk_updates);
  int_field("critic_warmup_updates")->setValue(options.transfer.critic_warmup_updates);
  double_field("source_weight")->setValue(options.transfer.source_weight);
  reset_log_std_->setChecked(options.transfer.reset_log_std);
  QStringList fresh;
  for (const std::string& name : options.transfer.fresh_tensors) {
    fresh << QString::fromStdString(name);
  }
  fresh_tensors_->setText(fresh.join(QStringLiteral(", ")));
  int_field("fresh_only_updates")->setValue(options.transfer.fresh_only_updates);
  ShowError(error_, QString());
}

rl::TrainerOptions TrainerSettingsDialog::options() const {
  rl::TrainerOptions options = base_;
  rl::PpoOptions& p = options.ppo;
  p.learning_rate = double_field("learning_rate")->value();
  p.learning_rate_final = double_field("learning_rate_final")->value();
  p.learning_rate_warmup_updates = int_field("learning_rate_warmup_updates")->value();
  p.gamma = double_field("gamma")->value();
  p.gae_lambda = double_field("gae_lambda")->value();
  p.clip_epsilon = double_field("clip_epsilon")->value();
  p.clip_epsilon_final = double_field("clip_epsilon_final")->value();
  p.entropy_coef = double_field("entropy_coef")->value();
  p.action_bound_coef = double_field("action_bound_coef")->value();
  p.value_coef = double_field("value_coef")->value();
  p.max_grad_norm = double_field("max_grad_norm")->value();
  p.ema_decay = double_field("ema_decay")->value();
  p.rollout_length = int_field("rollout_length")->value();
  p.minibatch_size = int_field("minibatch_size")->value();
  p.sampling = rl::ParseMinibatchSampling(sampling_->currentText().toStdString());
  p.num_minibatches = int_field("num_minibatches")->value();
  p.epochs = int_field("epochs")->value();
  options.num_envs = int_field("num_envs")->value();
  options.actor_threads = int_field("actor_threads")->value();
  options.learner_threads = int_field("learner_threads")->value();
  options.checkpoint_every_updates = int_field("checkpoint_every_updates")->value();
  options.transfer.freeze_trunk_updates = int_field("freeze_trunk_updates")->value();
  options.transfer.critic_warmup_updates = int_field("critic_warmup_updates")->value();
  options.transfer.source_weight = double_field("source_weight")->value();
  options.transfer.reset_log_std = reset_log_std_->isChecked();
  options.transfer.fresh_tensors.clear();
  for (const QString& name : fresh_tensors_->text().split(',', Qt::SkipEmptyParts)) {
    if (!name.trimmed().isEmpty())
      options.transfer.fresh_tensors.push_back(name.trimmed().toStdString());
  }
  options.transfer.fresh_only_updates = int_field("fresh_only_updates")->value();
  return options;
}

QString TrainerSettingsDialog::error() const {
  return error_->isHidden() ? QString() : error_->text();
}

rl::TrainerOptions TrainerSettingsDialog::Validated(const rl::TrainerOptions& options) {
  // the path of `asl train --config`: the strict reader, then the trainer's own validation
  rl::TrainerOptions checked = rl::TrainerOptionsFromJson(rl::ToJson(options), "training settings");
  rl::Validate(checked);
  return checked;
}

bool TrainerSettingsDialog::ImportConfig(const QString& path) {
  try {
    const std::string file = path.toStdString();
    const rl::TrainerOptions imported =
        Validated(rl::TrainerOptionsFromJson(ParseJsonText(ReadFile(file), file), file));
    SetOptions(imported);
    return true;
  } catch (const std::exception& error) {
    ShowError(error_, QString::fromUtf8(error.what()));
    return false;
  }
}

void TrainerSettingsDialog::accept() {
  try {
    base_ = Validated(options());
  } catch (const std::exception& error) {
    ShowError(error_, QString::fromUtf8(error.what()));
    return;
  }
  ShowError(error_, QString());
  QDialog::accept();
}

rl::TrainerOptions TrainerSettingsDialog::Load(QSettings& settings,
                                               const rl::TrainerOptions& defaults) {
  const QString text = settings.value(kTrainerOptionsKey).toString();
  if (text.isEmpty()) return defaults;
  try {
    return Validated(rl::TrainerOptionsFromJson(nlohmann::json::parse(text.toStdString()),
                                                "the saved training settings"));
  } catch (const std::exception&) {
    return defaults;  // written by another version: start from the defaults again
  }
}

void TrainerSettingsDialog::Save(QSettings& settings, const rl::TrainerOptions& options) {
  settings.setValue(kTrainerOptionsKey, QString::fromStdString(rl::ToJson(options).dump()));
}

}  // namespace asl::app
