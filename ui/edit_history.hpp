// edit_history.hpp: undo/redo for the look. One entry per completed edit (a whole
// slider drag, a reset, a combo choice), as the parameter values before and after,
// so undo restores exactly what the artist saw. An edit can carry more than the look
// (a groom stroke's texels, which the editor keeps under the entry's serial): undo and
// redo then say so through take_steps(). Knows no ImGui and no GL.
#pragma once

#include "params/fur_params.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace furlab {

class EditHistory {
public:
    explicit EditHistory(size_t limit = 500) : limit_(limit) {}

    // Records an edit from `before` to `after` (nothing if they are equal) and drops
    // the redo branch.
    void record(const Look& before, const Look& after);
    // Records an edit with a payload the caller keeps (even when the look did not
    // change); returns its serial.
    uint64_t record_with_payload(const Look& before, const Look& after);
    // The payload edits undone (undo) or redone since the last call, in order.
    struct Step {
        uint64_t serial = 0;
        bool undo = false;
    };
    std::vector<Step> take_steps() { return std::exchange(steps_, {}); }
    // Whether the entry `serial` is still held (not dropped by the limit or a new branch).
    bool holds(uint64_t serial) const;
    // Step back / forward; false (and `p` untouched) when there is nothing to do.
    bool undo(Look& p);
    bool redo(Look& p);

    bool can_undo() const { return position_ > 0; }
    bool can_redo() const { return position_ < entries_.size(); }
    size_t size() const { return entries_.size(); }
    size_t position() const { return position_; }

private:
    struct Entry {
        Look before, after;
        uint64_t serial = 0;
        bool payload = false;
    };
    std::vector<Step> steps_;
    uint64_t next_serial_ = 1;
    std::vector<Entry> entries_;
    size_t position_ = 0;  // entries_[0, position_) are done, the rest undone
    size_t limit_;
};

}  // namespace furlab
