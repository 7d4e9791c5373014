// look_revision.cpp: the revision of a look (see header).
#include "params/look_revision.hpp"

#include "params/coats.hpp"

namespace furlab {

uint64_t LookRevision::observe(const Look& look) {
    // exactly_equal compares values, formatting nothing: the cheap test of the two.
    if (!seen_ || !exactly_equal(look, last_)) {
        last_ = look;
        seen_ = true;
        ++revision_;
    }
    return revision_;
}

}  // namespace furlab
