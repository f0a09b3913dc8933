#pragma once

#include <QDir>
#include <QFile>
#include <QString>
#include <QStringList>

#include "app/gui/user_prompts.h"

// Shared helpers of the app/ Qt Test suites.

namespace asl::app::testing {

/// A shipped world file.
inline QString WorldPath(const QString& name) {
  return QStringLiteral(ASL_SOURCE_DIR "/assets/worlds/%1.json").arg(name);
}

/// Writes `text` to `path` (for hand-made bad files).
inline void WriteText(const QString& path, const QByteArray& text) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) qFatal("cannot write test file");
  file.write(text);
}

/// UserPrompts that records what it was asked and answers from fields set by the test.
class FakePrompts : public UserPrompts {
 public:
  struct Record {
    QStringList errors;          // "title: message"
    QStringList save_questions;  // world names asked about
    QString about_html;
  };

  /// The record lives in the test so it survives the window that owns the prompts.
  FakePrompts(Record* record, SaveChoice* save_choice, QString* open_path, QString* save_path)
      : record_(record), save_choice_(save_choice), open_path_(open_path), save_path_(save_path) {}

  void ShowError(QWidget*, const QString& title, const QString& message) override {
    record_->errors << title + ": " + message;
  }
  SaveChoice AskSaveChanges(QWidget*, const QString& world_name) override {
    record_->save_questions << world_name;
    return *save_choice_;
  }
  QString AskOpenPath(QWidget*, const QString&) override { return *open_path_; }
  QString AskSavePath(QWidget*, const QString&) override { return *save_path_; }
  void ShowAbout(QWidget*, const QString&, const QString& html) override {
    record_->about_html = html;
  }

 private:
  Record* record_;
  SaveChoice* save_choice_;
  QString* open_path_;
  QString* save_path_;
};

}  // namespace asl::app::testing
