// look_revision.hpp: a look's revision number, which changes when, and only when, the
// look changes (any field of any coat, or a shader parameter, compared exactly), and
// a comparison kept until one of its two looks' revisions changes. The editor asks
// every frame whether the look is unsaved, whether an edit is an undo step and
// whether the autosave is due: each of those compares two looks as a preset would
// save them, which formats every field of every coat as text. With these the
// formatting runs once per change, and an idle frame only compares numbers and
// fields. Not here: what the comparisons are (fur_params.hpp, coats.hpp).
#pragma once

#include "params/fur_params.hpp"

#include <cstdint>

namespace furlab {

class LookRevision {
public:
    // `look` as it is now: its revision, a new one if it differs from the last seen.
    uint64_t observe(const Look& look);
    uint64_t revision() const { return revision_; }

private:
    Look last_;
    uint64_t revision_ = 0;
    bool seen_ = false;
};

// The last answer of a comparison of two looks, by their revisions.
class KeptComparison {
public:
    // `compare()` when either revision changed since the last call, else its answer.
    template <class Compare> bool get(uint64_t a, uint64_t b, Compare&& compare) {
        if (!valid_ || a != a_ || b != b_) {
            answer_ = compare();
            a_ = a;
            b_ = b;
            valid_ = true;
        }
        return answer_;
    }
    void forget() { valid_ = false; }

private:
    uint64_t a_ = 0, b_ = 0;
    bool answer_ = false, valid_ = false;
};

}  // namespace furlab
