// edit_history.cpp: the undo/redo list (see header).
#include "ui/edit_history.hpp"

namespace furlab {

void EditHistory::record(const Look& before, const Look& after) {
    if (equal_as_saved(before, after)) return;
    entries_.resize(position_);
    entries_.push_back({before, after, next_serial_++, false});
    if (entries_.size() > limit_) entries_.erase(entries_.begin());
    position_ = entries_.size();
}

uint64_t EditHistory::record_with_payload(const Look& before, const Look& after) {
    entries_.resize(position_);
    const uint64_t serial = next_serial_++;
    entries_.push_back({before, after, serial, true});
    if (entries_.size() > limit_) entries_.erase(entries_.begin());
    position_ = entries_.size();
    return serial;
}

bool EditHistory::holds(uint64_t serial) const {
    for (const Entry& e : entries_)
        if (e.serial == serial) return true;
    return false;
}

bool EditHistory::undo(Look& p) {
    if (!can_undo()) return false;
    const Entry& e = entries_[--position_];
    p = e.before;
    if (e.payload) steps_.push_back({e.serial, true});
    return true;
}

bool EditHistory::redo(Look& p) {
    if (!can_redo()) return false;
    const Entry& e = entries_[position_++];
    p = e.after;
    if (e.payload) steps_.push_back({e.serial, false});
    return true;
}

}  // namespace furlab
