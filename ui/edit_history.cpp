// edit_history.cpp: the undo/redo list (see header).
#include "ui/edit_history.hpp"

namespace furlab {

void EditHistory::record(const Look& before, const Look& after) {
    if (equal_as_saved(before, after)) return;
    entries_.resize(position_);
    entries_.push_back({before, after});
    if (entries_.size() > limit_) entries_.erase(entries_.begin());
    position_ = entries_.size();
}

bool EditHistory::undo(Look& p) {
    if (!can_undo()) return false;
    p = entries_[--position_].before;
    return true;
}

bool EditHistory::redo(Look& p) {
    if (!can_redo()) return false;
    p = entries_[position_++].after;
    return true;
}

}  // namespace furlab
