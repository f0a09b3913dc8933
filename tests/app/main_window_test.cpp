// The main window: title and modified mark, opening bad files, the unsaved-edits prompt,
// recent files, remembered layout, status bar, About, shortcuts and screenshots.
#include "app/gui/main_window.h"

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "app/gui/about.h"
#include "app/gui/edit_commands.h"
#include "app/gui/properties_panel.h"
#include "app/gui/screenshots.h"
#include "app/gui/world_document.h"
#include "app/gui/world_scene.h"
#include "app/gui/world_view.h"
#include "common/error.h"

#include "test_support.h"

namespace asl::app {

using testing::FakePrompts;
using testing::WorldPath;

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void titleShowsWorldNameAndModifiedStar();
  void badWorldFileShowsErrorAndChangesNothing();
  void unsavedEditsPromptBeforeTheyAreLost();
  void closeAsksAndCanBeCancelled();
  void recentFilesNewestFirstAndPruned();
  void panelLayoutIsRemembered();
  void panelAddedLaterTakesItsSavedPlace();
  void statusBarShowsRunFiguresOnlyWhenReported();
  void aboutListsVersions();
  void menusHaveShortcuts();
  void propertiesPanelEditsAreUndoable();
  void typingInAFieldDoesNotTriggerToolKeys();
  void actionsMenuIsCreatedOnDemand();
  void screenshotsOfWindowAndEachPanel();

 private:
  std::unique_ptr<MainWindow> MakeWindow(bool restore_layout = true);
  void EditSomething(MainWindow& window);

  std::unique_ptr<QTemporaryDir> folder_;
  FakePrompts::Record record_;
  UserPrompts::SaveChoice save_choice_ = UserPrompts::SaveChoice::kCancel;
  QString open_path_;
  QString save_path_;
};

void MainWindowTest::init() {
  folder_ = std::make_unique<QTemporaryDir>();
  record_ = {};
  save_choice_ = UserPrompts::SaveChoice::kCancel;
  open_path_.clear();
  save_path_.clear();
}

void MainWindowTest::cleanup() { folder_.reset(); }

std::unique_ptr<MainWindow> MainWindowTest::MakeWindow(bool restore_layout) {
  auto window = std::make_unique<MainWindow>(
      MainWindowOptions{.settings_path = folder_->filePath("settings.ini"),
                        .restore_layout = restore_layout},
      std::make_unique<FakePrompts>(&record_, &save_choice_, &open_path_, &save_path_));
  return window;
}

void MainWindowTest::EditSomething(MainWindow& window) {
  WorldDocument* document = window.document();
  const ItemRef ref{ItemKind::kWall, 0};  // every world here has walls
  const ItemValue before = document->Value(ref);
  document->undo_stack()->push(
      new ChangeItemsCommand(document, {{ref, before, Translated(before, {0.25, 0.0})}}, "Move"));
}

void MainWindowTest::titleShowsWorldNameAndModifiedStar() {
  auto window = MakeWindow();
  QVERIFY(window->windowTitle().startsWith("untitled — "));
  QVERIFY(window->OpenWorld(WorldPath("simple")));
  QCOMPARE(window->windowTitle(), QStringLiteral("simple (simple.json) — Active SLAM Studio"));
  EditSomething(*window);
  QCOMPARE(window->windowTitle(), QStringLiteral("simple* (simple.json) — Active SLAM Studio"));
  window->document()->undo_stack()->undo();
  QCOMPARE(window->windowTitle(), QStringLiteral("simple (simple.json) — Active SLAM Studio"));
}

void MainWindowTest::badWorldFileShowsErrorAndChangesNothing() {
  auto window = MakeWindow();
  QVERIFY(window->OpenWorld(WorldPath("complex")));
  EditSomething(*window);
  const sim::WorldSpec before = window->document()->spec();
  const QString title = window->windowTitle();
  const int history = window->document()->undo_stack()->count();

  // a file with an unknown key
  const QString bad = folder_->filePath("typo.json");
  QFile source(WorldPath("simple"));
  QVERIFY(source.open(QIODevice::ReadOnly));
  QByteArray text = source.readAll();
  text.replace("\"min_clearance\"", "\"min_clearence\"");
  testing::WriteText(bad, text);

  save_choice_ = UserPrompts::SaveChoice::kDiscard;  // the edits may go, if the open succeeds
  QSignalSpy reset(window->document(), &WorldDocument::worldReset);
  QVERIFY(!window->OpenWorld(bad));
  QCOMPARE(record_.save_questions.size(), 1);
  QCOMPARE(record_.errors.size(), 1);
  const QString& error = record_.errors.front();
  QVERIFY2(error.startsWith("Cannot open world: "), qPrintable(error));
  QVERIFY2(error.contains("typo.json"), qPrintable(error));
  QVERIFY2(error.contains("min_clearence"), qPrintable(error));
  QCOMPARE(reset.count(), 0);
  QVERIFY(window->document()->spec() == before);
  QCOMPARE(window->document()->undo_stack()->count(), history);
  QCOMPARE(window->document()->file_path(), WorldPath("complex"));
  QCOMPARE(window->windowTitle(), title);
  QVERIFY(!window->RecentFiles().contains(QFileInfo(bad).absoluteFilePath()));
}

void MainWindowTest::unsavedEditsPromptBeforeTheyAreLost() {
  auto window = MakeWindow();
  QVERIFY(window->OpenWorld(WorldPath("simple")));
  EditSomething(*window);
  const sim::WorldSpec edited = window->document()->spec();

  // Cancel keeps everything
  save_choice_ = UserPrompts::SaveChoice::kCancel;
  QVERIFY(!window->NewWorld());
  QVERIFY(window->document()->spec() == edited);
  QVERIFY(!window->OpenWorld(WorldPath("complex")));
  QVERIFY(window->document()->spec() == edited);
  QCOMPARE(record_.save_questions, QStringList({"simple", "simple"}));

  // Save writes the file first (here Save As: the shipped file is not ours to overwrite)
  save_choice_ = UserPrompts::SaveChoice::kSave;
  window->document()->Reset(edited, QString());  // an unnamed copy, edited
  EditSomething(*window);
  const sim::WorldSpec unnamed = window->document()->spec();
  save_path_ = folder_->filePath("kept.json");
  QVERIFY(window->NewWorld());
  QVERIFY(QFileInfo::exists(save_path_));
  WorldDocument saved;
  saved.Load(save_path_);
  QVERIFY(saved.spec() == unnamed);
  QVERIFY(window->document()->spec() == WorldDocument::MakeNewWorld());
  QCOMPARE(window->RecentFiles().front(), QFileInfo(save_path_).absoluteFilePath());

  // Discard drops them
  EditSomething(*window);
  save_choice_ = UserPrompts::SaveChoice::kDiscard;
  QVERIFY(window->OpenWorld(WorldPath("unknown")));
  QCOMPARE(window->document()->spec().name, std::string("unknown"));
  QVERIFY(!window->document()->IsModified());

  // no edits, no question
  const qsizetype asked = record_.save_questions.size();
  QVERIFY(window->OpenWorld(WorldPath("simple")));
  QCOMPARE(record_.save_questions.size(), asked);
}

void MainWindowTest::closeAsksAndCanBeCancelled() {
  auto window = MakeWindow();
  window->show();
  QVERIFY(window->OpenWorld(WorldPath("simple")));
  EditSomething(*window);
  save_choice_ = UserPrompts::SaveChoice::kCancel;
  QVERIFY(!window->close());
  QVERIFY(window->isVisible());
  save_choice_ = UserPrompts::SaveChoice::kDiscard;
  QVERIFY(window->close());
}

void MainWindowTest::recentFilesNewestFirstAndPruned() {
  auto window = MakeWindow();
  const QString copy = folder_->filePath("copy.json");
  QVERIFY(QFile::copy(WorldPath("simple"), copy));
  QVERIFY(window->OpenWorld(WorldPath("simple")));
  QVERIFY(window->OpenWorld(copy));
  QVERIFY(window->OpenWorld(WorldPath("complex")));
  QVERIFY(window->OpenWorld(WorldPath("simple")));
  const QStringList expected = {QFileInfo(WorldPath("simple")).absoluteFilePath(),
                                QFileInfo(WorldPath("complex")).absoluteFilePath(),
                                QFileInfo(copy).absoluteFilePath()};
  QCOMPARE(window->RecentFiles(), expected);
  auto* recent = window->menuBar()->findChild<QMenu*>("menu_recent");
  QVERIFY(recent != nullptr);
  QCOMPARE(recent->actions().first()->text(), QStringLiteral("&1 simple.json"));

  // a recent file that has gone is dropped when it fails to open
  QVERIFY(QFile::remove(copy));
  QVERIFY(!window->OpenWorld(copy));
  QCOMPARE(window->RecentFiles(), expected.mid(0, 2));
  QCOMPARE(record_.errors.size(), 1);

  // and the list survives a restart
  window.reset();
  auto again = MakeWindow();
  QCOMPARE(again->RecentFiles(), expected.mid(0, 2));
}

void MainWindowTest::panelLayoutIsRemembered() {
  {
    auto window = MakeWindow();
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    auto* properties = window->findChild<QDockWidget*>("panel_properties");
    auto* history = window->findChild<QDockWidget*>("panel_history");
    QVERIFY(properties != nullptr && history != nullptr);
    QCOMPARE(window->dockWidgetArea(properties), Qt::RightDockWidgetArea);
    window->addDockWidget(Qt::LeftDockWidgetArea, properties);
    history->hide();
    QVERIFY(window->close());
  }
  auto window = MakeWindow();
  window->show();
  QVERIFY(QTest::qWaitForWindowExposed(window.get()));
  auto* properties = window->findChild<QDockWidget*>("panel_properties");
  auto* history = window->findChild<QDockWidget*>("panel_history");
  QCOMPARE(window->dockWidgetArea(properties), Qt::LeftDockWidgetArea);
  QVERIFY(!history->isVisible());
  QVERIFY(properties->isVisible());

  // without restoring, the default layout
  auto fresh = MakeWindow(false);
  fresh->show();
  QVERIFY(QTest::qWaitForWindowExposed(fresh.get()));
  QCOMPARE(fresh->dockWidgetArea(fresh->findChild<QDockWidget*>("panel_properties")),
           Qt::RightDockWidgetArea);
  QVERIFY(fresh->findChild<QDockWidget*>("panel_history")->isVisible());
}

void MainWindowTest::panelAddedLaterTakesItsSavedPlace() {
  {
    auto window = MakeWindow();
    window->show();
    QDockWidget* camera =
        window->AddPanel("camera", "Camera", new QLabel("frames"), Qt::RightDockWidgetArea);
    QCOMPARE(window->dockWidgetArea(camera), Qt::RightDockWidgetArea);
    window->addDockWidget(Qt::BottomDockWidgetArea, camera);
    QVERIFY(window->close());
  }
  auto window = MakeWindow();
  window->show();
  // added after construction, as the live views will be
  QDockWidget* camera =
      window->AddPanel("camera", "Camera", new QLabel("frames"), Qt::RightDockWidgetArea);
  QCOMPARE(window->dockWidgetArea(camera), Qt::BottomDockWidgetArea);
  auto* panels = window->menuBar()->findChild<QMenu*>("menu_view");
  QVERIFY(panels != nullptr);
  bool listed = false;
  for (QMenu* menu : panels->findChildren<QMenu*>()) {
    for (QAction* action : menu->actions()) listed = listed || action == camera->toggleViewAction();
  }
  QVERIFY(listed);
}

void MainWindowTest::statusBarShowsRunFiguresOnlyWhenReported() {
  auto window = MakeWindow();
  window->show();
  auto* episode = window->findChild<QLabel*>("status_episode");
  auto* steps = window->findChild<QLabel*>("status_steps");
  auto* sim_time = window->findChild<QLabel*>("status_sim_time");
  auto* fps = window->findChild<QLabel*>("status_fps");
  QVERIFY(episode && steps && sim_time && fps);
  QVERIFY(!episode->isVisible());
  window->SetRunStatus({.sim_time_s = 12.34, .steps_per_s = 987.0, .episode = 3, .fps = 29.6});
  QVERIFY(episode->isVisible());
  QCOMPARE(episode->text(), QStringLiteral("episode 3"));
  QCOMPARE(steps->text(), QStringLiteral("987 steps/s"));
  QCOMPARE(sim_time->text(), QStringLiteral("sim 12.3 s"));
  QCOMPARE(fps->text(), QStringLiteral("30 FPS"));
  window->ClearRunStatus();
  QVERIFY(!episode->isVisible());
}

void MainWindowTest::aboutListsVersions() {
  auto window = MakeWindow();
  auto* about = window->findChild<QAction*>("action_about");
  QVERIFY(about != nullptr);
  about->trigger();
  QVERIFY(record_.about_html.contains(ApplicationVersion()));
  QVERIFY(record_.about_html.contains(QString::fromLatin1(qVersion())));
  QVERIFY(record_.about_html.contains("Eigen"));
  QVERIFY(record_.about_html.contains("World file format"));
  QCOMPARE(ApplicationVersion(), QStringLiteral("0.1.0"));
}

void MainWindowTest::menusHaveShortcuts() {
  auto window = MakeWindow();
  const auto shortcut = [&](const char* name) {
    auto* action = window->findChild<QAction*>(name);
    return action == nullptr ? QKeySequence() : action->shortcut();
  };
  QCOMPARE(shortcut("action_new"), QKeySequence(QKeySequence::New));
  QCOMPARE(shortcut("action_open"), QKeySequence(QKeySequence::Open));
  QCOMPARE(shortcut("action_save"), QKeySequence(QKeySequence::Save));
  QCOMPARE(shortcut("action_undo"), QKeySequence(QKeySequence::Undo));
  QCOMPARE(shortcut("action_redo"), QKeySequence(QKeySequence::Redo));
  QCOMPARE(shortcut("action_copy"), QKeySequence(QKeySequence::Copy));
  QCOMPARE(shortcut("action_paste"), QKeySequence(QKeySequence::Paste));
  QCOMPARE(shortcut("action_delete"), QKeySequence(QKeySequence::Delete));
  QCOMPARE(shortcut("tool_wall"), QKeySequence(Qt::Key_W));
  QCOMPARE(shortcut("tool_select"), QKeySequence(Qt::Key_S));

  // the undo action follows the stack
  auto* undo = window->findChild<QAction*>("action_undo");
  QVERIFY(window->OpenWorld(WorldPath("simple")));
  QVERIFY(!undo->isEnabled());
  EditSomething(*window);
  QVERIFY(undo->isEnabled());
  undo->trigger();
  QVERIFY(!window->document()->IsModified());

  // a tool action switches the editor's tool
  window->findChild<QAction*>("tool_pedestrian")->trigger();
  QCOMPARE(window->scene()->tool(), EditorTool::kPedestrian);
  // edit actions follow the selection
  auto* remove = window->findChild<QAction*>("action_delete");
  window->scene()->SetTool(EditorTool::kSelect);
  QVERIFY(!remove->isEnabled());
  window->scene()->SelectRefs({{ItemKind::kObstacle, 1}});
  QVERIFY(remove->isEnabled());
  const size_t count = window->document()->spec().obstacles.size();
  remove->trigger();
  QCOMPARE(window->document()->spec().obstacles.size(), count - 1);
}

void MainWindowTest::propertiesPanelEditsAreUndoable() {
  auto window = MakeWindow();
  window->show();
  QVERIFY(window->OpenWorld(WorldPath("complex")));
  // "column 1" is obstacles[9]: a moving box
  const ItemRef ref{ItemKind::kObstacle, 9};
  QCOMPARE(window->document()->spec().obstacles[9].name, std::string("column 1"));
  window->scene()->SelectRefs({ref});
  PropertiesPanel* panel = window->properties_panel();
  QCOMPARE(panel->current(), std::optional<ItemRef>(ref));
  auto* size_x = panel->findChild<QDoubleSpinBox*>("obstacle_size_x");
  auto* period = panel->findChild<QDoubleSpinBox*>("motion_period");
  auto* moves = panel->findChild<QCheckBox*>("obstacle_moves");
  QVERIFY(size_x && period && moves);
  QCOMPARE(size_x->value(), 0.4);
  QCOMPARE(period->value(), 16.0);
  QVERIFY(moves->isChecked());

  size_x->setValue(0.6);
  QCOMPARE(window->document()->spec().obstacles[9].shape.box_size_m.x(), 0.6);
  size_x->stepUp();
  size_x->stepUp();
  // three changes of one field: one undo step
  QCOMPARE(window->document()->undo_stack()->count(), 1);
  QVERIFY(std::abs(window->document()->spec().obstacles[9].shape.box_size_m.x() - 0.7) < 1e-9);

  // the period sets the speed: path 2.3 m there and back in 10 s
  period->setValue(10.0);
  const sim::Motion& motion = *window->document()->spec().obstacles[9].motion;
  QVERIFY(std::abs(sim::MotionPeriod(motion) - 10.0) < 1e-9);
  QVERIFY(std::abs(motion.speed_mps - 2.0 * 2.3 / 10.0) < 1e-9);

  // making it static leaves it where its path had it at t = 0
  const sim::Pose2 at_start = sim::ObstaclePoseAt(window->document()->spec().obstacles[9], 0.0);
  moves->setChecked(false);
  const sim::Obstacle& still = window->document()->spec().obstacles[9];
  QVERIFY(!still.motion.has_value());
  QCOMPARE(still.pose.x, at_start.x);
  QCOMPARE(still.pose.y, at_start.y);

  // every step undoes, back to the file's value
  QCOMPARE(window->document()->undo_stack()->count(), 3);
  while (window->document()->undo_stack()->canUndo()) window->document()->undo_stack()->undo();
  WorldDocument file;
  file.Load(WorldPath("complex"));
  QVERIFY(window->document()->spec() == file.spec());
  QCOMPARE(size_x->value(), 0.4);  // the panel follows undo
}

void MainWindowTest::typingInAFieldDoesNotTriggerToolKeys() {
  auto window = MakeWindow();
  window->show();
  window->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window.get()));
  QVERIFY(window->OpenWorld(WorldPath("simple")));
  window->scene()->SelectRefs({{ItemKind::kObstacle, 0}});
  auto* name = window->properties_panel()->findChild<QLineEdit*>("obstacle_name");
  QVERIFY(name != nullptr);
  name->setFocus();
  name->selectAll();
  // "c", "b", "w", "x" are tool keys in the editor, Delete deletes there; here they are text
  QTest::keyClicks(name, "cwbx");
  QTest::keyClick(name, Qt::Key_Backspace);
  QTest::keyClick(name, Qt::Key_Return);
  QCOMPARE(window->scene()->tool(), EditorTool::kSelect);
  QCOMPARE(window->document()->spec().obstacles.size(), size_t{4});
  QCOMPARE(window->document()->spec().obstacles[0].name, std::string("cwb"));
  // the same keys in the editor switch tools
  window->view()->setFocus();
  QTest::keyClick(window->view(), Qt::Key_W);
  QCOMPARE(window->scene()->tool(), EditorTool::kWall);
}

void MainWindowTest::actionsMenuIsCreatedOnDemand() {
  auto window = MakeWindow();
  QVERIFY(window->menuBar()->findChild<QMenu*>("menu_run") == nullptr);
  QMenu* run = window->ActionsMenu();
  QCOMPARE(window->ActionsMenu(), run);
  const QList<QAction*> menus = window->menuBar()->actions();
  // just before Help
  QCOMPARE(menus.at(menus.size() - 2), run->menuAction());
  QCOMPARE(menus.back()->text(), QStringLiteral("&Help"));
}

void MainWindowTest::screenshotsOfWindowAndEachPanel() {
  auto window = MakeWindow(false);
  QVERIFY(window->OpenWorld(WorldPath("complex")));
  SelectShowcaseItem(*window);
  QCOMPARE(window->scene()->SelectedRefs().size(), size_t{1});
  const QString out = folder_->filePath("shots");
  const QStringList files = WriteScreenshots(*window, out, {.window_size = QSize(1200, 760)});
  QCOMPARE(files.size(), 2 + static_cast<qsizetype>(window->panels().size()));
  for (const QString name : {"main_window.png", "editor.png", "panel_palette.png",
                             "panel_properties.png", "panel_history.png"}) {
    const QImage image(QDir(out).filePath(name));
    QVERIFY2(!image.isNull(), qPrintable(name));
    // drawn, not blank: many distinct colours
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 4) {
      for (int x = 0; x < image.width(); x += 4) colours.insert(image.pixel(x, y));
    }
    QVERIFY2(colours.size() > 8, qPrintable(name));
  }
  const QImage main(QDir(out).filePath("main_window.png"));
  QCOMPARE(main.size() / main.devicePixelRatio(), QSize(1200, 760));

  // a folder that cannot be made is an error naming it
  testing::WriteText(folder_->filePath("file"), "x");
  QVERIFY_THROWS_EXCEPTION(InputError, WriteScreenshots(*window, folder_->filePath("file/sub")));
}

}  // namespace asl::app

QTEST_MAIN(asl::app::MainWindowTest)
#include "main_window_test.moc"
