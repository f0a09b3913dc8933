#pragma once

#include <QDialog>
#include <QString>
#include <QStringList>
#include <cstdint>

#include "rl/options.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSettings;
class QSpinBox;

/// @file
/// The dialogs of Run ▸ Train… and Run ▸ Training settings…: what to train (algorithm, steps,
/// world, seed, observation, camera, run folder) and the trainer's hyperparameters. Both remember
/// their last values in the window's QSettings.

namespace asl::app {

/// What Run ▸ Train… trains: the choices of the Train dialog.
struct TrainSetup {
  QString algo = QStringLiteral("rppo");  ///< a name rl::ParseAlgo accepts
  qint64 total_steps = 500'000;           ///< environment steps, summed over envs
  /// The world file; empty or the current document's file: the world being edited (with its
  /// unsaved edits).
  QString world_path;
  quint64 seed = 1;              ///< the run's seed (envs, network, sampling)
  bool use_depth = false;        ///< RGB-D instead of RGB
  bool include_state = false;    ///< the state vector (last v, ω)
  double camera_fov_deg = 57.0;  ///< the camera's horizontal field of view (°; Kinect v1: 57)
  int range_sectors = 0;         ///< the lidar's range sectors in the state (0: none)
  int range_history = 1;  ///< scans whose sectors the state keeps, newest first (1: the last)
  QString run_folder;     ///< where run.json, the checkpoint and the CSVs go

  /// The last values, from `settings` (defaults where missing).
  static TrainSetup Load(QSettings& settings);
  /// Remembers these values in `settings`.
  void Save(QSettings& settings) const;
};

/// The algorithms the Train dialog offers: rppo, ppo, conv, and every further name that
/// rl::ParseAlgo accepts (d3qn when rl/ has it).
QStringList AvailableAlgorithms();

/// Run ▸ Train…: one form for a TrainSetup. OK is refused (with the reason shown in the dialog)
/// for an empty run folder or a world file that does not exist.
class TrainDialog : public QDialog {
  Q_OBJECT

 public:
  /// `current_world` is the document's file (may be empty for an unsaved world).
  TrainDialog(const TrainSetup& setup, const QString& current_world, QWidget* parent = nullptr);

  /// The values in the form.
  TrainSetup setup() const;
  /// Fills the form.
  void SetSetup(const TrainSetup& setup);
  /// The reason OK was refused (empty when none).
  QString error() const;

  void accept() override;

 private:
  QString current_world_;
  QComboBox* algo_ = nullptr;
  QLineEdit* steps_ = nullptr;
  QLineEdit* world_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QComboBox* observation_ = nullptr;
  QCheckBox* state_ = nullptr;
  QDoubleSpinBox* camera_fov_ = nullptr;
  QSpinBox* range_sectors_ = nullptr;
  QSpinBox* range_history_ = nullptr;
  QLineEdit* run_folder_ = nullptr;
  QLabel* error_ = nullptr;
};

/// Run ▸ Training settings…: the hyperparameters of rl::TrainerOptions (PPO, envs, threads,
/// transfer warm-up). OK validates them exactly as `asl train --config` does (the strict JSON
/// reader, then rl::Validate) and stays open with the message when they are invalid.
class TrainerSettingsDialog : public QDialog {
  Q_OBJECT

 public:
  TrainerSettingsDialog(const rl::TrainerOptions& options, QWidget* parent = nullptr);

  /// The options in the form (not validated).
  rl::TrainerOptions options() const;
  /// Fills the form.
  void SetOptions(const rl::TrainerOptions& options);
  /// Replaces the form by a JSON config file (as `asl train --config`); false with the error
  /// shown in the dialog when it does not parse or validate.
  bool ImportConfig(const QString& path);
  /// The validation message shown (empty when valid).
  QString error() const;
  /// The spin boxes, by their objectName ("learning_rate", "minibatch_size", ...), for tests.
  QDoubleSpinBox* double_field(const QString& name) const;
  QSpinBox* int_field(const QString& name) const;

  void accept() override;

  /// Validates `options` as `asl train --config` does. @throws InputError naming the field.
  static rl::TrainerOptions Validated(const rl::TrainerOptions& options);
  /// The options remembered in `settings` (defaults when none or stale).
  static rl::TrainerOptions Load(QSettings& settings, const rl::TrainerOptions& defaults);
  /// Remembers `options` in `settings`.
  static void Save(QSettings& settings, const rl::TrainerOptions& options);

 private:
  QDoubleSpinBox* AddDouble(const QString& name, int decimals);
  QSpinBox* AddInt(const QString& name);

  rl::TrainerOptions base_;  ///< the fields the form does not show come from here
  QComboBox* sampling_ = nullptr;
  QCheckBox* reset_log_std_ = nullptr;
  QLineEdit* fresh_tensors_ = nullptr;  ///< transfer.fresh_tensors, comma-separated
  QLabel* error_ = nullptr;
};

}  // namespace asl::app
