#include "app/gui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>

#include "app/gui/about.h"
#include "app/gui/icons.h"
#include "app/gui/palette_panel.h"
#include "app/gui/properties_panel.h"
#include "app/gui/world_document.h"
#include "app/gui/world_scene.h"
#include "app/gui/world_view.h"
#include "common/error.h"

namespace asl::app {
namespace {

constexpr int kMaxRecentFiles = 8;
const char* const kRecentKey = "recent_files";
const char* const kGeometryKey = "window/geometry";
const char* const kStateKey = "window/state";
const char* const kGridKey = "editor/grid_step_m";
const char* const kSnapKey = "editor/snap_to_grid";
const char* const kFolderKey = "editor/last_folder";
// bump when the set of panels changes so that an old saved layout is not half-applied
constexpr int kLayoutVersion = 1;

QString IconName(EditorTool tool) {
  switch (tool) {
    case EditorTool::kSelect:
      return "select";
    case EditorTool::kWall:
      return "wall";
    case EditorTool::kCabinet:
      return "cabinet";
    case EditorTool::kBin:
      return "bin";
    case EditorTool::kBox:
      return "box";
    case EditorTool::kColumn:
      return "column";
    case EditorTool::kPedestrian:
      return "pedestrian";
    case EditorTool::kRobotStart:
      return "robot";
  }
  return {};
}

QKeySequence ToolShortcut(EditorTool tool) {
  switch (tool) {
    case EditorTool::kSelect:
      return QKeySequence(Qt::Key_S);
    case EditorTool::kWall:
      return QKeySequence(Qt::Key_W);
    case EditorTool::kCabinet:
      return QKeySequence(Qt::Key_C);
    case EditorTool::kBin:
      return QKeySequence(Qt::Key_B);
    case EditorTool::kBox:
      return QKeySequence(Qt::Key_X);
    case EditorTool::kColumn:
      return QKeySequence(Qt::Key_M);
    case EditorTool::kPedestrian:
      return QKeySequence(Qt::Key_P);
    case EditorTool::kRobotStart:
      return QKeySequence(Qt::Key_R);
  }
  return {};
}

QString ToolTipFor(EditorTool tool) {
  switch (tool) {
    case EditorTool::kSelect:
      return "Select, move, rotate and resize (drag the handles)";
    case EditorTool::kWall:
      return "Drag a wall from one end to the other";
    case EditorTool::kCabinet:
      return "Drag a rectangle for a cabinet (yellow box)";
    case EditorTool::kBin:
      return "Drag from the centre of a bin (blue cylinder) out to its radius";
    case EditorTool::kBox:
      return "Drag a rectangle for a box (black)";
    case EditorTool::kColumn:
      return "Drag the path of a moving column, from its first waypoint to its last";
    case EditorTool::kPedestrian:
      return "Drag the path a pedestrian walks back and forth";
    case EditorTool::kRobotStart:
      return "Click for a fixed start pose, drag for a random spawn region";
  }
  return {};
}

QAction* MakeAction(QObject* parent, const QString& name, const QString& text, const QString& icon,
                    const QKeySequence& shortcut, const QString& tip) {
  auto* action = new QAction(text, parent);
  action->setObjectName(name);
  if (!icon.isEmpty()) action->setIcon(LoadIcon(icon));
  if (!shortcut.isEmpty()) action->setShortcut(shortcut);
  if (!tip.isEmpty()) action->setStatusTip(tip);
  return action;
}

}  // namespace

MainWindow::MainWindow(const MainWindowOptions& options, std::unique_ptr<UserPrompts> prompts,
                       QWidget* parent)
    : QMainWindow(parent), prompts_(std::move(prompts)) {
  if (!prompts_) prompts_ = std::make_unique<DialogPrompts>();
  settings_ = options.settings_path.isEmpty()
                  ? std::make_unique<QSettings>()
                  : std::make_unique<QSettings>(options.settings_path, QSettings::IniFormat);
  setObjectName("main_window");
  setWindowIcon(LoadIcon("app"));
  setDockNestingEnabled(true);

  document_ = new WorldDocument(this);
  scene_ = new WorldScene(document_, this);
  view_ = new WorldView(scene_, this);
  view_->setObjectName("editor_view");
  setCentralWidget(view_);

  CreateActions();
  CreatePanels();
  CreateMenus();
  CreateToolBars();
  CreateStatusBar();
  default_state_ = saveState(kLayoutVersion);
  resize(1280, 800);
  if (options.restore_layout) {
    RestoreSettings();
    layout_restored_ = true;
  }

  connect(document_, &WorldDocument::modifiedChanged, this, &MainWindow::UpdateTitle);
  connect(document_, &WorldDocument::filePathChanged, this, &MainWindow::UpdateTitle);
  connect(document_, &WorldDocument::propertiesChanged, this, &MainWindow::UpdateTitle);
  connect(document_, &WorldDocument::worldReset, view_, &WorldView::FitWorld);
  connect(scene_, &WorldScene::selectedRefsChanged, this, &MainWindow::UpdateEditActions);
  connect(scene_, &WorldScene::clipboardChanged, this, &MainWindow::UpdateEditActions);
  connect(scene_, &WorldScene::toolChanged, this, [this](EditorTool tool) {
    for (QAction* action : tool_actions_) {
      if (action->data().value<EditorTool>() == tool) action->setChecked(true);
    }
  });
  UpdateTitle();
  UpdateEditActions();
  view_->FitWorld();
}

MainWindow::~MainWindow() {
  // panels and the view use the scene and the document: delete them first, in that order
  for (QDockWidget* dock : panels_) delete dock;
  panels_.clear();
  delete view_;
  delete scene_;
  delete document_;
}

void MainWindow::CreateActions() {
  new_action_ =
      MakeAction(this, "action_new", "&New world", "new", QKeySequence::New, "Start a new world");
  connect(new_action_, &QAction::triggered, this, [this] { NewWorld(); });
  open_action_ = MakeAction(this, "action_open", "&Open world...", "open", QKeySequence::Open,
                            "Open a world file");
  connect(open_action_, &QAction::triggered, this, [this] {
    const QString path = prompts_->AskOpenPath(this, SuggestedFolder());
    if (!path.isEmpty()) OpenWorld(path);
  });
  save_action_ =
      MakeAction(this, "action_save", "&Save", "save", QKeySequence::Save, "Save the world");
  connect(save_action_, &QAction::triggered, this, [this] { Save(); });
  save_as_action_ = MakeAction(this, "action_save_as", "Save &as...", "", QKeySequence::SaveAs,
                               "Save the world to another file");
  connect(save_as_action_, &QAction::triggered, this, [this] { SaveAs(); });
  quit_action_ = MakeAction(this, "action_quit", "&Quit", "", QKeySequence::Quit, "Quit");
  connect(quit_action_, &QAction::triggered, this, &QWidget::close);

  QUndoStack* stack = document_->undo_stack();
  undo_action_ = stack->createUndoAction(this, "&Undo");
  undo_action_->setObjectName("action_undo");
  undo_action_->setIcon(LoadIcon("undo"));
  undo_action_->setShortcut(QKeySequence::Undo);
  redo_action_ = stack->createRedoAction(this, "&Redo");
  redo_action_->setObjectName("action_redo");
  redo_action_->setIcon(LoadIcon("redo"));
  redo_action_->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});

  cut_action_ = MakeAction(this, "action_cut", "Cu&t", "cut", QKeySequence::Cut,
                           "Copy the selection and delete it");
  connect(cut_action_, &QAction::triggered, this, [this] {
    scene_->CopySelection();
    scene_->DeleteSelection();
  });
  copy_action_ = MakeAction(this, "action_copy", "&Copy", "copy", QKeySequence::Copy,
                            "Copy the selected walls and obstacles");
  connect(copy_action_, &QAction::triggered, scene_, &WorldScene::CopySelection);
  paste_action_ = MakeAction(this, "action_paste", "&Paste", "paste", QKeySequence::Paste,
                             "Paste the copied items, shifted");
  connect(paste_action_, &QAction::triggered, scene_, &WorldScene::Paste);
  duplicate_action_ = MakeAction(this, "action_duplicate", "D&uplicate", "",
                                 QKeySequence(Qt::CTRL | Qt::Key_D), "Copy and paste in one go");
  connect(duplicate_action_, &QAction::triggered, this, [this] {
    scene_->CopySelection();
    scene_->Paste();
  });
  delete_action_ = MakeAction(this, "action_delete", "&Delete", "delete", QKeySequence::Delete,
                              "Delete the selected walls and obstacles");
  delete_action_->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
  connect(delete_action_, &QAction::triggered, scene_, &WorldScene::DeleteSelection);
  select_all_action_ = MakeAction(this, "action_select_all", "Select &all", "",
                                  QKeySequence::SelectAll, "Select every element");
  connect(select_all_action_, &QAction::triggered, this, [this] {
    scene_->SetTool(EditorTool::kSelect);
    std::vector<ItemRef> refs;
    const sim::WorldSpec& spec = document_->spec();
    for (size_t i = 0; i < spec.walls.size(); ++i) refs.push_back({ItemKind::kWall, int(i)});
    for (size_t i = 0; i < spec.obstacles.size(); ++i) {
      refs.push_back({ItemKind::kObstacle, int(i)});
    }
    scene_->SelectRefs(refs);
  });

  zoom_in_action_ =
      MakeAction(this, "action_zoom_in", "Zoom &in", "zoom_in", QKeySequence::ZoomIn, "Zoom in");
  connect(zoom_in_action_, &QAction::triggered, view_, &WorldView::ZoomIn);
  zoom_out_action_ = MakeAction(this, "action_zoom_out", "Zoom &out", "zoom_out",
                                QKeySequence::ZoomOut, "Zoom out");
  connect(zoom_out_action_, &QAction::triggered, view_, &WorldView::ZoomOut);
  fit_action_ = MakeAction(this, "action_fit", "&Fit world", "fit",
                           QKeySequence(Qt::CTRL | Qt::Key_0), "Show the whole world");
  connect(fit_action_, &QAction::triggered, view_, &WorldView::FitWorld);
  snap_action_ =
      MakeAction(this, "action_snap", "Snap to &grid", "grid", QKeySequence(Qt::CTRL | Qt::Key_G),
                 "Snap points, moves and sizes to the grid; yaw to 15°");
  snap_action_->setCheckable(true);
  snap_action_->setChecked(scene_->options().snap_to_grid);
  connect(snap_action_, &QAction::toggled, this, [this](bool on) {
    EditorOptions options = scene_->options();
    options.snap_to_grid = on;
    scene_->SetOptions(options);
  });

  auto* tools = new QActionGroup(this);
  tools->setExclusive(true);
  for (const EditorTool tool : AllEditorTools()) {
    QAction* action = MakeAction(this, "tool_" + IconName(tool), ToolName(tool), IconName(tool),
                                 ToolShortcut(tool), ToolTipFor(tool));
    action->setToolTip(QStringLiteral("%1 (%2)\n%3")
                           .arg(ToolName(tool), ToolShortcut(tool).toString(), ToolTipFor(tool)));
    action->setCheckable(true);
    action->setData(QVariant::fromValue(tool));
    action->setChecked(tool == scene_->tool());
    tools->addAction(action);
    connect(action, &QAction::triggered, this, [this, tool] { scene_->SetTool(tool); });
    tool_actions_.append(action);
  }

  about_action_ = MakeAction(this, "action_about", "&About Active SLAM Studio", "app",
                             QKeySequence(), "Versions of the application and its libraries");
  connect(about_action_, &QAction::triggered, this, [this] {
    prompts_->ShowAbout(this, QStringLiteral("About Active SLAM Studio"), AboutHtml());
  });
}

void MainWindow::CreatePanels() {
  palette_ = new PalettePanel(scene_, tool_actions_, snap_action_);
  AddPanel("palette", "Palette", palette_, Qt::LeftDockWidgetArea);
  properties_ = new PropertiesPanel(document_, scene_);
  // scrolls rather than forcing the window taller than the screen
  auto* scroll = new QScrollArea;
  scroll->setWidget(properties_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(properties_->sizeHint().width() + 16);
  QDockWidget* properties = AddPanel("properties", "Properties", scroll, Qt::RightDockWidgetArea);
  history_ = new QUndoView(document_->undo_stack());
  history_->setEmptyLabel(QStringLiteral("<opened>"));
  QDockWidget* history = AddPanel("history", "History", history_, Qt::RightDockWidgetArea);
  // the properties get most of the height; the history a few lines
  resizeDocks({properties, history}, {560, 140}, Qt::Vertical);
}

QDockWidget* MainWindow::AddPanel(const QString& id, const QString& title, QWidget* widget,
                                  Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName("panel_" + id);
  dock->setWidget(widget);
  dock->setAllowedAreas(Qt::AllDockWidgetAreas);
  // a panel added after the saved layout was applied takes its saved place too
  if (!layout_restored_ || !restoreDockWidget(dock)) addDockWidget(area, dock);
  panels_.push_back(dock);
  if (panels_menu_ != nullptr) panels_menu_->addAction(dock->toggleViewAction());
  return dock;
}

void MainWindow::AddFileAction(QAction* action) {
  file_menu_->insertAction(file_extras_separator_, action);
}

QMenu* MainWindow::ActionsMenu() {
  if (actions_menu_ == nullptr) {
    actions_menu_ = new QMenu(QStringLiteral("&Run"), this);
    actions_menu_->setObjectName("menu_run");
    menuBar()->insertMenu(help_menu_->menuAction(), actions_menu_);
  }
  return actions_menu_;
}

void MainWindow::CreateMenus() {
  file_menu_ = menuBar()->addMenu(QStringLiteral("&File"));
  file_menu_->setObjectName("menu_file");
  file_menu_->addAction(new_action_);
  file_menu_->addAction(open_action_);
  recent_menu_ = file_menu_->addMenu(QStringLiteral("Open &recent"));
  recent_menu_->setObjectName("menu_recent");
  file_menu_->addSeparator();
  file_menu_->addAction(save_action_);
  file_menu_->addAction(save_as_action_);
  file_extras_separator_ = file_menu_->addSeparator();
  file_menu_->addAction(quit_action_);
  RebuildRecentMenu();

  QMenu* edit = menuBar()->addMenu(QStringLiteral("&Edit"));
  edit->setObjectName("menu_edit");
  edit->addAction(undo_action_);
  edit->addAction(redo_action_);
  edit->addSeparator();
  edit->addAction(cut_action_);
  edit->addAction(copy_action_);
  edit->addAction(paste_action_);
  edit->addAction(duplicate_action_);
  edit->addAction(delete_action_);
  edit->addSeparator();
  edit->addAction(select_all_action_);

  QMenu* tools = menuBar()->addMenu(QStringLiteral("&Tools"));
  tools->setObjectName("menu_tools");
  tools->addActions(tool_actions_);

  view_menu_ = menuBar()->addMenu(QStringLiteral("&View"));
  view_menu_->setObjectName("menu_view");
  view_menu_->addAction(zoom_in_action_);
  view_menu_->addAction(zoom_out_action_);
  view_menu_->addAction(fit_action_);
  view_menu_->addSeparator();
  view_menu_->addAction(snap_action_);
  view_menu_->addSeparator();
  panels_menu_ = view_menu_->addMenu(QStringLiteral("&Panels"));
  for (QDockWidget* dock : panels_) panels_menu_->addAction(dock->toggleViewAction());
  QAction* reset_layout = view_menu_->addAction(QStringLiteral("&Reset layout"));
  reset_layout->setObjectName("action_reset_layout");
  connect(reset_layout, &QAction::triggered, this, [this] {
    restoreState(default_state_, kLayoutVersion);
    for (QDockWidget* dock : panels_) dock->show();
  });

  help_menu_ = menuBar()->addMenu(QStringLiteral("&Help"));
  help_menu_->setObjectName("menu_help");
  help_menu_->addAction(about_action_);
  QAction* about_qt = help_menu_->addAction(QStringLiteral("About &Qt"));
  connect(about_qt, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::CreateToolBars() {
  QToolBar* file = addToolBar(QStringLiteral("File"));
  file->setObjectName("toolbar_file");
  file->addAction(new_action_);
  file->addAction(open_action_);
  file->addAction(save_action_);
  file->addSeparator();
  file->addAction(undo_action_);
  file->addAction(redo_action_);
  file->addSeparator();
  file->addAction(delete_action_);

  QToolBar* tools = addToolBar(QStringLiteral("Tools"));
  tools->setObjectName("toolbar_tools");
  tools->addActions(tool_actions_);

  QToolBar* view = addToolBar(QStringLiteral("View"));
  view->setObjectName("toolbar_view");
  view->addAction(zoom_in_action_);
  view->addAction(zoom_out_action_);
  view->addAction(fit_action_);
  view->addAction(snap_action_);
  for (QToolBar* bar : {file, tools, view}) {
    bar->setIconSize(QSize(22, 22));
    view_menu_->insertAction(panels_menu_->menuAction(), bar->toggleViewAction());
  }
}

void MainWindow::CreateStatusBar() {
  const auto add_label = [this](const QString& name, int min_width) {
    auto* label = new QLabel;
    label->setObjectName(name);
    label->setMinimumWidth(min_width);
    statusBar()->addPermanentWidget(label);
    return label;
  };
  sim_time_label_ = add_label("status_sim_time", 90);
  steps_label_ = add_label("status_steps", 90);
  episode_label_ = add_label("status_episode", 80);
  fps_label_ = add_label("status_fps", 60);
  cursor_label_ = add_label("status_cursor", 150);
  zoom_label_ = add_label("status_zoom", 90);
  ClearRunStatus();
  connect(view_, &WorldView::cursorMoved, this, [this](double x, double y) {
    cursor_label_->setText(QStringLiteral("x %1 m  y %2 m").arg(x, 0, 'f', 2).arg(y, 0, 'f', 2));
  });
  connect(view_, &WorldView::zoomChanged, this, [this](double pixels_per_m) {
    zoom_label_->setText(QStringLiteral("%1 px/m").arg(pixels_per_m, 0, 'f', 0));
  });
  statusBar()->showMessage(QStringLiteral("Ready"), 3000);
}

void MainWindow::SetRunStatus(const RunStatus& status) {
  sim_time_label_->setText(QStringLiteral("sim %1 s").arg(status.sim_time_s, 0, 'f', 1));
  steps_label_->setText(QStringLiteral("%1 steps/s").arg(status.steps_per_s, 0, 'f', 0));
  episode_label_->setText(QStringLiteral("episode %1").arg(status.episode));
  fps_label_->setText(QStringLiteral("%1 FPS").arg(status.fps, 0, 'f', 0));
  for (QLabel* label : {sim_time_label_, steps_label_, episode_label_, fps_label_}) label->show();
}

void MainWindow::ClearRunStatus() {
  for (QLabel* label : {sim_time_label_, steps_label_, episode_label_, fps_label_}) {
    label->clear();
    label->hide();
  }
}

void MainWindow::RestoreSettings() {
  restoreGeometry(settings_->value(kGeometryKey).toByteArray());
  restoreState(settings_->value(kStateKey).toByteArray(), kLayoutVersion);
  EditorOptions options = scene_->options();
  options.grid_step_m = settings_->value(kGridKey, options.grid_step_m).toDouble();
  if (!(options.grid_step_m > 0.0 && options.grid_step_m <= 10.0)) {
    options.grid_step_m = EditorOptions{}.grid_step_m;
  }
  options.snap_to_grid = settings_->value(kSnapKey, options.snap_to_grid).toBool();
  scene_->SetOptions(options);
  snap_action_->setChecked(options.snap_to_grid);
  palette_->SyncFromScene();
}

void MainWindow::SaveLayout() {
  settings_->setValue(kGeometryKey, saveGeometry());
  settings_->setValue(kStateKey, saveState(kLayoutVersion));
  settings_->setValue(kGridKey, scene_->options().grid_step_m);
  settings_->setValue(kSnapKey, scene_->options().snap_to_grid);
  settings_->sync();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!MaybeSave()) {
    event->ignore();
    return;
  }
  SaveLayout();
  event->accept();
}

bool MainWindow::MaybeSave() {
  if (!document_->IsModified()) return true;
  switch (prompts_->AskSaveChanges(this, document_->DisplayName())) {
    case UserPrompts::SaveChoice::kSave:
      return Save();
    case UserPrompts::SaveChoice::kDiscard:
      return true;
    case UserPrompts::SaveChoice::kCancel:
      break;
  }
  return false;
}

bool MainWindow::NewWorld() {
  if (!MaybeSave()) return false;
  document_->Reset(WorldDocument::MakeNewWorld(), QString());
  scene_->SetTool(EditorTool::kSelect);
  statusBar()->showMessage(QStringLiteral("New world"), 3000);
  return true;
}

bool MainWindow::OpenWorld(const QString& path) {
  if (!MaybeSave()) return false;
  try {
    document_->Load(path);
  } catch (const std::exception& error) {
    // an InputError names the file, the field and the fix; show it as it is
    prompts_->ShowError(this, QStringLiteral("Cannot open world"),
                        QString::fromStdString(error.what()));
    statusBar()->showMessage(QStringLiteral("Could not open %1").arg(QFileInfo(path).fileName()),
                             5000);
    if (!QFileInfo::exists(path)) RemoveRecent(path);
    return false;
  }
  settings_->setValue(kFolderKey, QFileInfo(path).absolutePath());
  AddRecent(path);
  scene_->SetTool(EditorTool::kSelect);
  statusBar()->showMessage(QStringLiteral("Opened %1").arg(QFileInfo(path).fileName()), 3000);
  return true;
}

bool MainWindow::Save() {
  if (document_->file_path().isEmpty()) return SaveAs();
  try {
    document_->SaveAs(document_->file_path());
  } catch (const std::exception& error) {
    prompts_->ShowError(this, QStringLiteral("Cannot save world"),
                        QString::fromStdString(error.what()));
    return false;
  }
  AddRecent(document_->file_path());
  statusBar()->showMessage(
      QStringLiteral("Saved %1").arg(QFileInfo(document_->file_path()).fileName()), 3000);
  return true;
}

bool MainWindow::SaveAs() {
  const QString suggested =
      document_->file_path().isEmpty()
          ? QDir(SuggestedFolder()).filePath(document_->DisplayName() + QStringLiteral(".json"))
          : document_->file_path();
  const QString path = prompts_->AskSavePath(this, suggested);
  if (path.isEmpty()) return false;
  try {
    document_->SaveAs(path);
  } catch (const std::exception& error) {
    prompts_->ShowError(this, QStringLiteral("Cannot save world"),
                        QString::fromStdString(error.what()));
    return false;
  }
  settings_->setValue(kFolderKey, QFileInfo(path).absolutePath());
  AddRecent(path);
  statusBar()->showMessage(QStringLiteral("Saved %1").arg(QFileInfo(path).fileName()), 3000);
  return true;
}

QString MainWindow::SuggestedFolder() const {
  if (!document_->file_path().isEmpty()) return QFileInfo(document_->file_path()).absolutePath();
  return settings_->value(kFolderKey, QDir::currentPath()).toString();
}

QStringList MainWindow::RecentFiles() const { return settings_->value(kRecentKey).toStringList(); }

void MainWindow::AddRecent(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList files = RecentFiles();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  settings_->setValue(kRecentKey, files);
  RebuildRecentMenu();
}

void MainWindow::RemoveRecent(const QString& path) {
  QStringList files = RecentFiles();
  files.removeAll(QFileInfo(path).absoluteFilePath());
  settings_->setValue(kRecentKey, files);
  RebuildRecentMenu();
}

void MainWindow::RebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList files = RecentFiles();
  for (int i = 0; i < files.size(); ++i) {
    QAction* action = recent_menu_->addAction(
        QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(files[i]).fileName()));
    action->setToolTip(files[i]);
    action->setStatusTip(files[i]);
    const QString path = files[i];
    connect(action, &QAction::triggered, this, [this, path] { OpenWorld(path); });
  }
  if (!files.isEmpty()) {
    recent_menu_->addSeparator();
    QAction* clear = recent_menu_->addAction(QStringLiteral("Clear list"));
    connect(clear, &QAction::triggered, this, [this] {
      settings_->remove(kRecentKey);
      RebuildRecentMenu();
    });
  }
  recent_menu_->setEnabled(!files.isEmpty());
}

void MainWindow::UpdateTitle() {
  const QString file =
      document_->file_path().isEmpty()
          ? QString()
          : QStringLiteral(" (%1)").arg(QFileInfo(document_->file_path()).fileName());
  setWindowTitle(QStringLiteral("%1%2%3 — Active SLAM Studio")
                     .arg(document_->DisplayName(), document_->IsModified() ? "*" : "", file));
}

void MainWindow::UpdateEditActions() {
  bool removable = false;
  for (const ItemRef& ref : scene_->SelectedRefs()) {
    removable = removable || ref.kind != ItemKind::kRobotStart;
  }
  for (QAction* action : {cut_action_, copy_action_, duplicate_action_, delete_action_}) {
    action->setEnabled(removable);
  }
  paste_action_->setEnabled(scene_->CanPaste());
}

}  // namespace asl::app
