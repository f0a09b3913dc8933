#pragma once

#include <QList>
#include <QWidget>

class QAction;
class QCheckBox;
class QComboBox;

/// @file
/// The palette: one button per editor tool (the main window's tool actions) and the grid
/// settings (spacing, snapping).

namespace asl::app {

class WorldScene;

/// The editor's palette panel. `scene` must outlive it.
class PalettePanel : public QWidget {
  Q_OBJECT

 public:
  /// `tool_actions` are checkable actions, one per tool, in palette order; `snap_action`
  /// toggles grid snapping.
  PalettePanel(WorldScene* scene, const QList<QAction*>& tool_actions, QAction* snap_action,
               QWidget* parent = nullptr);

  /// Shows the scene's grid spacing in the combo box.
  void SyncFromScene();

 private:
  WorldScene* scene_;
  QComboBox* grid_step_ = nullptr;
};

}  // namespace asl::app
