#pragma once

#include <QString>
#include <QUndoCommand>
#include <utility>
#include <vector>

#include "app/gui/world_document.h"

/// @file
/// The undoable edits of the world editor. Each works on a `WorldDocument` by value: it
/// stores what it needs to redo and to undo, and calls the document's mutators.

namespace asl::app {

/// Adds walls and obstacles at the end of their lists (placing, pasting, duplicating).
class InsertItemsCommand : public QUndoCommand {
 public:
  /// `values` must be walls or obstacles. `document` must outlive the command.
  InsertItemsCommand(WorldDocument* document, std::vector<ItemValue> values, const QString& text);
  void redo() override;
  void undo() override;
  /// Where the items are after redo(), in the order given.
  const std::vector<ItemRef>& inserted() const { return inserted_; }

 private:
  WorldDocument* document_;
  std::vector<ItemValue> values_;
  std::vector<ItemRef> inserted_;
};

/// Removes walls and obstacles (delete, cut). The robot start cannot be removed.
class RemoveItemsCommand : public QUndoCommand {
 public:
  /// `refs` must name existing walls or obstacles.
  RemoveItemsCommand(WorldDocument* document, std::vector<ItemRef> refs, const QString& text);
  void redo() override;
  void undo() override;

 private:
  WorldDocument* document_;
  std::vector<std::pair<ItemRef, ItemValue>> removed_;  // ascending by (kind, index)
};

/// One element's value before and after an edit.
struct ItemChange {
  ItemRef ref;
  ItemValue before;
  ItemValue after;
};

/// Changes the values of elements in place (move, rotate, resize, a property, a waypoint).
/// Consecutive changes with the same non-zero `merge_key` on the same elements merge into one
/// undo step (a spin box stepped five times is one edit).
class ChangeItemsCommand : public QUndoCommand {
 public:
  ChangeItemsCommand(WorldDocument* document, std::vector<ItemChange> changes, const QString& text,
                     int merge_key = 0);
  void redo() override;
  void undo() override;
  int id() const override { return merge_key_ == 0 ? -1 : kId; }
  bool mergeWith(const QUndoCommand* other) override;

  static constexpr int kId = 1001;

 private:
  WorldDocument* document_;
  std::vector<ItemChange> changes_;
  int merge_key_ = 0;
};

/// Changes the world-wide fields (name, bounds, seed).
class SetPropertiesCommand : public QUndoCommand {
 public:
  SetPropertiesCommand(WorldDocument* document, WorldProperties before, WorldProperties after,
                       const QString& text);
  void redo() override;
  void undo() override;

 private:
  WorldDocument* document_;
  WorldProperties before_;
  WorldProperties after_;
};

}  // namespace asl::app
