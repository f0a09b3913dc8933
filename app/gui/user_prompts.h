#pragma once

#include <QString>

class QWidget;

/// @file
/// Everything the main window asks the user or tells them in a modal dialog goes through this
/// interface, so that tests can answer without a dialog blocking them. `DialogPrompts` is the
/// real thing (message boxes and file dialogs).

namespace asl::app {

/// Modal questions and messages of the main window.
class UserPrompts {
 public:
  /// What to do with unsaved edits before they would be lost.
  enum class SaveChoice { kSave, kDiscard, kCancel };

  virtual ~UserPrompts() = default;
  /// Shows an error (e.g. a world file's validation message).
  virtual void ShowError(QWidget* parent, const QString& title, const QString& message) = 0;
  /// Asks whether to save the edits of `world_name` first.
  virtual SaveChoice AskSaveChanges(QWidget* parent, const QString& world_name) = 0;
  /// Asks for a world file to open, starting in `folder`; empty when cancelled.
  virtual QString AskOpenPath(QWidget* parent, const QString& folder) = 0;
  /// Asks where to save, suggesting `suggested_path`; empty when cancelled.
  virtual QString AskSavePath(QWidget* parent, const QString& suggested_path) = 0;
  /// Shows the About box (`html` is rich text).
  virtual void ShowAbout(QWidget* parent, const QString& title, const QString& html) = 0;
};

/// UserPrompts with Qt's message boxes and file dialogs.
class DialogPrompts : public UserPrompts {
 public:
  void ShowError(QWidget* parent, const QString& title, const QString& message) override;
  SaveChoice AskSaveChanges(QWidget* parent, const QString& world_name) override;
  QString AskOpenPath(QWidget* parent, const QString& folder) override;
  QString AskSavePath(QWidget* parent, const QString& suggested_path) override;
  void ShowAbout(QWidget* parent, const QString& title, const QString& html) override;
};

}  // namespace asl::app
