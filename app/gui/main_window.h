#pragma once

#include <QMainWindow>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "app/gui/user_prompts.h"

class QDockWidget;
class QLabel;
class QMenu;
class QSettings;
class QUndoView;

/// @file
/// The main window of Active SLAM Studio: the world editor in the centre, dockable panels
/// (their layout remembered in QSettings), menus with shortcuts, toolbars and a status bar.
/// Later panels (3D view, camera, plots, map) are added with AddPanel(), and their actions
/// (train, fine-tune, Active SLAM) go into ActionsMenu().

namespace asl::app {

class PalettePanel;
class PropertiesPanel;
class WorldDocument;
class WorldScene;
class WorldView;

/// How the main window is set up.
struct MainWindowOptions {
  /// INI file for the window layout, recent files and editor settings; empty: the user's
  /// settings (QSettings for organisation and application name).
  QString settings_path;
  /// Restore the layout saved in the settings (off gives the default layout).
  bool restore_layout = true;
};

/// What a running simulation or training job reports for the status bar.
struct RunStatus {
  double sim_time_s = 0.0;   ///< simulated time of the current run (s)
  double steps_per_s = 0.0;  ///< control steps per wall-clock second
  int episode = 0;           ///< current episode number, from 1
  double fps = 0.0;          ///< frames per second drawn by the live views
};

/// The main window. Owns the document, scene, view and panels. GUI thread only.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// `prompts` answers dialogs; null gives real message boxes and file dialogs.
  explicit MainWindow(const MainWindowOptions& options = {},
                      std::unique_ptr<UserPrompts> prompts = nullptr, QWidget* parent = nullptr);
  ~MainWindow() override;

  WorldDocument* document() const { return document_; }
  WorldScene* scene() const { return scene_; }
  WorldView* view() const { return view_; }
  PropertiesPanel* properties_panel() const { return properties_; }

  /// Opens a world file after asking about unsaved edits. A bad file shows its validation
  /// message and changes nothing. Returns true when the world was opened.
  bool OpenWorld(const QString& path);
  /// Starts a new world after asking about unsaved edits. Returns true when it did.
  bool NewWorld();
  /// Saves to the current file (asks for one if there is none). Returns true when saved.
  bool Save();
  /// Asks for a file and saves there. Returns true when saved.
  bool SaveAs();
  /// The recently opened or saved files, newest first.
  QStringList RecentFiles() const;

  /// Adds a dockable panel; `id` names it in the saved layout ("camera", "plots") and in
  /// screenshot file names. The panel's show/hide action goes into the View menu.
  QDockWidget* AddPanel(const QString& id, const QString& title, QWidget* widget,
                        Qt::DockWidgetArea area);
  /// The panels, in the order added.
  const std::vector<QDockWidget*>& panels() const { return panels_; }
  /// The menu for run actions (train, fine-tune, Active SLAM); created on first use.
  QMenu* ActionsMenu();
  /// Adds `action` to the File menu, above Quit (checkpoints, overlays).
  void AddFileAction(QAction* action);
  /// The window's settings (layout, recent files; the controllers keep their dialogs' last
  /// values and the finished runs here). GUI thread only.
  QSettings& settings() const { return *settings_; }

  /// Shows a run's figures in the status bar (hidden until the first report).
  void SetRunStatus(const RunStatus& status);
  /// Hides the run figures (no run active).
  void ClearRunStatus();

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void CreateActions();
  void CreateMenus();
  void CreateToolBars();
  void CreatePanels();
  void CreateStatusBar();
  void RestoreSettings();
  void SaveLayout();
  bool MaybeSave();
  void UpdateTitle();
  void UpdateEditActions();
  void AddRecent(const QString& path);
  void RemoveRecent(const QString& path);
  void RebuildRecentMenu();
  QString SuggestedFolder() const;

  std::unique_ptr<UserPrompts> prompts_;
  std::unique_ptr<QSettings> settings_;
  WorldDocument* document_ = nullptr;
  WorldScene* scene_ = nullptr;
  WorldView* view_ = nullptr;
  PropertiesPanel* properties_ = nullptr;
  PalettePanel* palette_ = nullptr;
  QUndoView* history_ = nullptr;
  std::vector<QDockWidget*> panels_;
  QMenu* file_menu_ = nullptr;
  QAction* file_extras_separator_ = nullptr;  ///< AddFileAction inserts above this
  QMenu* recent_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  QMenu* panels_menu_ = nullptr;
  QMenu* actions_menu_ = nullptr;
  QMenu* help_menu_ = nullptr;
  QList<QAction*> tool_actions_;
  QAction* new_action_ = nullptr;
  QAction* open_action_ = nullptr;
  QAction* save_action_ = nullptr;
  QAction* save_as_action_ = nullptr;
  QAction* quit_action_ = nullptr;
  QAction* undo_action_ = nullptr;
  QAction* redo_action_ = nullptr;
  QAction* cut_action_ = nullptr;
  QAction* copy_action_ = nullptr;
  QAction* paste_action_ = nullptr;
  QAction* duplicate_action_ = nullptr;
  QAction* delete_action_ = nullptr;
  QAction* select_all_action_ = nullptr;
  QAction* zoom_in_action_ = nullptr;
  QAction* zoom_out_action_ = nullptr;
  QAction* fit_action_ = nullptr;
  QAction* snap_action_ = nullptr;
  QAction* about_action_ = nullptr;
  QLabel* cursor_label_ = nullptr;
  QLabel* zoom_label_ = nullptr;
  QLabel* sim_time_label_ = nullptr;
  QLabel* steps_label_ = nullptr;
  QLabel* episode_label_ = nullptr;
  QLabel* fps_label_ = nullptr;
  QByteArray default_state_;
  bool layout_restored_ = false;
};

}  // namespace asl::app
