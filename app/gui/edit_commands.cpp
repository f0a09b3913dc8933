#include "app/gui/edit_commands.h"

#include <algorithm>

#include "common/assert.h"

namespace asl::app {
namespace {

ItemKind KindOf(const ItemValue& value) {
  if (std::holds_alternative<sim::Wall>(value)) return ItemKind::kWall;
  if (std::holds_alternative<sim::Obstacle>(value)) return ItemKind::kObstacle;
  return ItemKind::kRobotStart;
}

}  // namespace

InsertItemsCommand::InsertItemsCommand(WorldDocument* document, std::vector<ItemValue> values,
                                       const QString& text)
    : QUndoCommand(text), document_(document), values_(std::move(values)) {
  ASL_DEMAND(document_ != nullptr);
  for (const ItemValue& value : values_) ASL_DEMAND(KindOf(value) != ItemKind::kRobotStart);
}

void InsertItemsCommand::redo() {
  inserted_.clear();
  for (const ItemValue& value : values_) {
    const ItemKind kind = KindOf(value);
    const int index =
        static_cast<int>(kind == ItemKind::kWall ? document_->spec().walls.size()
                                                 : document_->spec().obstacles.size());
    const ItemRef ref{kind, index};
    document_->Insert(ref, value);
    inserted_.push_back(ref);
  }
}

void InsertItemsCommand::undo() {
  // remove in reverse order so each index is still the last of its list
  for (auto it = inserted_.rbegin(); it != inserted_.rend(); ++it) document_->Remove(*it);
}

RemoveItemsCommand::RemoveItemsCommand(WorldDocument* document, std::vector<ItemRef> refs,
                                       const QString& text)
    : QUndoCommand(text), document_(document) {
  ASL_DEMAND(document_ != nullptr);
  std::sort(refs.begin(), refs.end());
  refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
  for (const ItemRef& ref : refs) {
    ASL_DEMAND(ref.kind != ItemKind::kRobotStart && document_->Contains(ref));
    removed_.emplace_back(ref, document_->Value(ref));
  }
}

void RemoveItemsCommand::redo() {
  // highest index first, so the lower indices stay valid
  for (auto it = removed_.rbegin(); it != removed_.rend(); ++it) document_->Remove(it->first);
}

void RemoveItemsCommand::undo() {
  // lowest index first: each lands back at its original position
  for (const auto& [ref, value] : removed_) document_->Insert(ref, value);
}

ChangeItemsCommand::ChangeItemsCommand(WorldDocument* document, std::vector<ItemChange> changes,
                                       const QString& text, int merge_key)
    : QUndoCommand(text), document_(document), changes_(std::move(changes)), merge_key_(merge_key) {
  ASL_DEMAND(document_ != nullptr);
  for (const ItemChange& change : changes_) {
    ASL_DEMAND(KindOf(change.before) == change.ref.kind && KindOf(change.after) == change.ref.kind);
  }
}

void ChangeItemsCommand::redo() {
  for (const ItemChange& change : changes_) document_->SetValue(change.ref, change.after);
}

void ChangeItemsCommand::undo() {
  for (auto it = changes_.rbegin(); it != changes_.rend(); ++it) {
    document_->SetValue(it->ref, it->before);
  }
}

bool ChangeItemsCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const ChangeItemsCommand*>(other);
  if (next == nullptr || next->merge_key_ != merge_key_ ||
      next->changes_.size() != changes_.size()) {
    return false;
  }
  for (size_t i = 0; i < changes_.size(); ++i) {
    if (next->changes_[i].ref != changes_[i].ref) return false;
  }
  bool unchanged = true;
  for (size_t i = 0; i < changes_.size(); ++i) {
    changes_[i].after = next->changes_[i].after;
    unchanged = unchanged && changes_[i].after == changes_[i].before;
  }
  // stepped back to where it started: the merged step does nothing and leaves the history
  setObsolete(unchanged);
  return true;
}

SetPropertiesCommand::SetPropertiesCommand(WorldDocument* document, WorldProperties before,
                                           WorldProperties after, const QString& text)
    : QUndoCommand(text),
      document_(document),
      before_(std::move(before)),
      after_(std::move(after)) {
  ASL_DEMAND(document_ != nullptr);
}

void SetPropertiesCommand::redo() { document_->SetProperties(after_); }

void SetPropertiesCommand::undo() { document_->SetProperties(before_); }

}  // namespace asl::app
