#pragma once

#include <QGraphicsScene>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "app/gui/scene_items.h"
#include "app/gui/world_document.h"

/// @file
/// The top-down world editor's scene: mirrors a WorldDocument and turns mouse gestures into
/// edit commands (place by click-drag, select, rubber band, move, handles).

namespace asl::app {

/// What a left-button press does in the editor.
enum class EditorTool {
  kSelect,      ///< select, move, and drag handles
  kWall,        ///< drag from one end to the other
  kCabinet,     ///< drag a rectangle (a click places the default size)
  kBin,         ///< drag from the centre out to the radius
  kBox,         ///< drag a rectangle
  kColumn,      ///< a moving column: drag its path from first to last waypoint
  kPedestrian,  ///< a walking person: drag its path
  kRobotStart,  ///< click: a fixed start pose; drag: a spawn region
};

/// The tools in palette order, with their display names.
std::vector<EditorTool> AllEditorTools();
/// The display name of a tool ("Moving column").
QString ToolName(EditorTool tool);

/// The editor's tunables.
struct EditorOptions {
  double grid_step_m = 0.25;      ///< grid spacing (m); usually 0.1-0.5
  bool snap_to_grid = true;       ///< snap placed points, moves and sizes to the grid
  double rotation_step_deg = 15;  ///< yaw snapping while rotating with snapping on (deg)
  double paste_offset_m = 0.5;    ///< pasted copies are shifted by this in x and y (m)
};

/// The value a tool places when dragged from `from_W` to `to_W` (equal points: a click).
/// @pre tool is a placing tool (not kSelect or kRobotStart).
ItemValue MakePlacedItem(EditorTool tool, const Eigen::Vector2d& from_W,
                         const Eigen::Vector2d& to_W);

/// The robot start after the robot-start tool is clicked at `from_W` (a fixed pose there, same
/// heading) or dragged from `from_W` to `to_W` (a spawn region, no fixed pose).
sim::RobotStart PlacedRobotStart(const sim::RobotStart& current, const Eigen::Vector2d& from_W,
                                 const Eigen::Vector2d& to_W);

/// The scene. Owns its items; `document` must outlive it.
class WorldScene : public QGraphicsScene {
  Q_OBJECT

 public:
  explicit WorldScene(WorldDocument* document, QObject* parent = nullptr);
  ~WorldScene() override;

  EditorTool tool() const { return tool_; }
  const EditorOptions& options() const { return options_; }
  void SetOptions(const EditorOptions& options);

  /// The selected elements, sorted.
  std::vector<ItemRef> SelectedRefs() const;
  /// Selects exactly `refs` (unknown ones are ignored).
  void SelectRefs(const std::vector<ItemRef>& refs);
  /// The item showing `ref`, or null.
  ElementItem* ItemFor(const ItemRef& ref) const;
  /// The handles shown now (for the single selected element, with the select tool).
  std::vector<HandleItem*> Handles() const;
  /// The world's bounds in scene coordinates.
  QRectF WorldRect() const;

  /// Removes the selected walls and obstacles as one undo step (the robot start stays).
  void DeleteSelection();
  /// Copies the selected walls and obstacles to the editor's clipboard.
  void CopySelection();
  /// Inserts the clipboard, shifted by `paste_offset_m` per paste, and selects the copies.
  void Paste();
  /// True when Paste() has something to insert.
  bool CanPaste() const { return !clipboard_.empty(); }
  /// Moves the selection by `delta_W` (m) as one undo step.
  void MoveSelection(const Eigen::Vector2d& delta_W);

 public slots:
  void SetTool(asl::app::EditorTool tool);

 signals:
  void toolChanged(asl::app::EditorTool tool);
  /// The selected elements changed (also after undo/redo rebuilt the items).
  void selectedRefsChanged();
  void clipboardChanged();

 protected:
  void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
  /// With a moving obstacle selected: on its path inserts a waypoint, on a waypoint removes it.
  void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void drawBackground(QPainter* painter, const QRectF& rect) override;

 private:
  // A gesture in progress between press and release.
  struct Drag {
    enum class Kind { kMove, kHandle, kPlace } kind = Kind::kMove;
    Eigen::Vector2d press_W = Eigen::Vector2d::Zero();     // snapped where placing
    std::vector<std::pair<ItemRef, ItemValue>> originals;  // kMove, kHandle
    Eigen::Vector2d anchor_W = Eigen::Vector2d::Zero();    // kMove: the pressed item's anchor
    HandleRole role = HandleRole::kRotate;                 // kHandle
    int handle_index = 0;                                  // kHandle
    bool moved = false;
  };

  double SnapStep() const { return options_.snap_to_grid ? options_.grid_step_m : 0.0; }
  void Rebuild();
  void OnItemChanged(const ItemRef& ref);
  void OnSelectionChanged();
  void UpdateHandles();
  void UpdateSceneRect();
  void BeginMove(ElementItem* pressed, const Eigen::Vector2d& p_W);
  void FinishDrag();
  void UpdatePlacePreview(const Eigen::Vector2d& p_W);

  WorldDocument* document_;
  EditorTool tool_ = EditorTool::kSelect;
  EditorOptions options_;
  std::map<ItemRef, ElementItem*> items_;
  std::vector<HandleItem*> handles_;
  std::optional<Drag> drag_;
  ElementItem* preview_ = nullptr;
  std::vector<ItemValue> clipboard_;
  int paste_count_ = 0;
  bool rebuilding_ = false;
};

}  // namespace asl::app

Q_DECLARE_METATYPE(asl::app::EditorTool)
