#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <variant>

// moc (Qt 6.4) cannot parse <concepts>, which <compare> pulls in; it needs none of these
#ifndef Q_MOC_RUN
#include <compare>

#include "sim/world_spec.h"
#endif

/// @file
/// The world being edited: one `sim::WorldSpec` value, its file and its undo history. Every
/// edit is a QUndoCommand (app/gui/edit_commands.h) that calls the mutators below, so saving
/// is just `sim::SaveWorld(spec())` and the graphics scene only mirrors the value.

namespace asl::app {

/// Which part of the world an element of the editor is.
enum class ItemKind { kWall, kObstacle, kRobotStart };

/// One element of the world: a wall or obstacle by index, or the robot start (index 0).
/// Indices are positions in `WorldSpec::walls` / `obstacles`; they shift when items before
/// them are inserted or removed.
struct ItemRef {
  ItemKind kind = ItemKind::kObstacle;
  int index = 0;
  auto operator<=>(const ItemRef&) const = default;
};

/// The value of one element, as edit commands store it.
using ItemValue = std::variant<sim::Wall, sim::Obstacle, sim::RobotStart>;

/// The world-wide fields the editor changes as one unit.
struct WorldProperties {
  std::string name;
  sim::Bounds bounds;
  uint64_t seed = 1;
  bool operator==(const WorldProperties&) const = default;
};

/// The document: owns the spec and the undo stack. Not thread-safe (GUI thread only).
class WorldDocument : public QObject {
  Q_OBJECT

 public:
  explicit WorldDocument(QObject* parent = nullptr);

  /// The world as it is now.
  const sim::WorldSpec& spec() const { return spec_; }
  /// The undo history; push edit commands here, never call the mutators directly.
  QUndoStack* undo_stack() { return &undo_stack_; }
  /// The file the world was read from or last saved to; empty for a new world.
  const QString& file_path() const { return file_path_; }
  /// True when there are edits since the last load or save.
  bool IsModified() const { return !undo_stack_.isClean(); }
  /// The world's name, or "untitled" when it has none.
  QString DisplayName() const;

  /// A new world: a 10 m x 10 m room (four walls) with a spawn region, no file, no history.
  static sim::WorldSpec MakeNewWorld();

  /// Replaces the whole world (new or opened): clears the history, marks it unmodified.
  void Reset(sim::WorldSpec spec, const QString& file_path);
  /// Reads and validates `path`, then replaces the world. On failure nothing changes.
  /// @throws InputError with the validation message (file, field, fix).
  void Load(const QString& path);
  /// Validates and writes the world atomically to `path`, which becomes the file path; marks
  /// the world unmodified. On failure nothing changes. @throws InputError.
  void SaveAs(const QString& path);

  /// The value of one element. @pre `ref` names an existing element.
  ItemValue Value(const ItemRef& ref) const;
  /// True when `ref` names an existing element.
  bool Contains(const ItemRef& ref) const;
  /// The world-wide fields.
  WorldProperties Properties() const;

  /// @name Mutators for edit commands only (they do not record history).
  /// @{
  /// Replaces an element's value; the variant's type must match `ref.kind`.
  void SetValue(const ItemRef& ref, const ItemValue& value);
  /// Inserts a wall or obstacle so that it gets index `ref.index`.
  void Insert(const ItemRef& ref, const ItemValue& value);
  /// Removes a wall or obstacle.
  void Remove(const ItemRef& ref);
  /// Replaces the world-wide fields.
  void SetProperties(const WorldProperties& properties);
  /// @}

 signals:
  /// One element's value changed (indices unchanged).
  void itemChanged(asl::app::ItemRef ref);
  /// Elements were inserted or removed, or the whole world was replaced: indices may have moved.
  void structureChanged();
  /// Name, bounds or seed changed.
  void propertiesChanged();
  /// The world was replaced by New or Open.
  void worldReset();
  /// The file path changed (Open, Save As).
  void filePathChanged(const QString& path);
  /// Modified state changed (an edit after a save, an undo back to it, a save).
  void modifiedChanged(bool modified);

 private:
  sim::WorldSpec spec_;
  QString file_path_;
  QUndoStack undo_stack_;
};

}  // namespace asl::app

Q_DECLARE_METATYPE(asl::app::ItemRef)
