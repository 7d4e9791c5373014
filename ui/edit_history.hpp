// edit_history.hpp: undo/redo for the look. One entry per completed edit (a whole
// slider drag, a reset, a combo choice), as the parameter values before and after,
// so undo restores exactly what the artist saw. Knows no ImGui and no GL.
#pragma once

#include "params/fur_params.hpp"

#include <cstddef>
#include <vector>

namespace furlab {

class EditHistory {
public:
    explicit EditHistory(size_t limit = 500) : limit_(limit) {}

    // Records an edit from `before` to `after` (nothing if they are equal) and drops
    // the redo branch.
    void record(const Look& before, const Look& after);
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
    };
    std::vector<Entry> entries_;
    size_t position_ = 0;  // entries_[0, position_) are done, the rest undone
    size_t limit_;
};

}  // namespace furlab
