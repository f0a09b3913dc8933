#include "app/gui/user_prompts.h"

#include <QFileDialog>
#include <QMessageBox>

namespace asl::app {
namespace {
const QString kWorldFilter = QStringLiteral("World files (*.json);;All files (*)");
}  // namespace

void DialogPrompts::ShowError(QWidget* parent, const QString& title, const QString& message) {
  QMessageBox box(QMessageBox::Critical, title, message, QMessageBox::Ok, parent);
  box.setTextInteractionFlags(Qt::TextSelectableByMouse);  // messages get copied into reports
  box.exec();
}

UserPrompts::SaveChoice DialogPrompts::AskSaveChanges(QWidget* parent, const QString& world_name) {
  QMessageBox box(QMessageBox::Warning, QStringLiteral("Unsaved changes"),
                  QStringLiteral("The world \"%1\" has unsaved changes.").arg(world_name),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, parent);
  box.setInformativeText(QStringLiteral("Save them before continuing?"));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return SaveChoice::kSave;
    case QMessageBox::Discard:
      return SaveChoice::kDiscard;
    default:
      return SaveChoice::kCancel;
  }
}

QString DialogPrompts::AskOpenPath(QWidget* parent, const QString& folder) {
  return QFileDialog::getOpenFileName(parent, QStringLiteral("Open world"), folder, kWorldFilter);
}

QString DialogPrompts::AskSavePath(QWidget* parent, const QString& suggested_path) {
  QString path = QFileDialog::getSaveFileName(parent, QStringLiteral("Save world as"),
                                              suggested_path, kWorldFilter);
  if (!path.isEmpty() && !path.contains('.')) path += QStringLiteral(".json");
  return path;
}

void DialogPrompts::ShowAbout(QWidget* parent, const QString& title, const QString& html) {
  QMessageBox::about(parent, title, html);
}

}  // namespace asl::app
