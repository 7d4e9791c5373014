// param_search.hpp: the panel's search box. An artist types "wind" and sees the wind
// group; "tip col" finds the tip colour. A field matches when every word of the query
// is found, ignoring case and British or American spelling (colour/color, grey/gray),
// in its label, key, group or description. Pure text matching
// on the field table (no ImGui), unit-tested; the panel hides what does not match.
#pragma once

#include "params/fur_params.hpp"

#include <string_view>

namespace furlab {

// Whether `field` matches `query` (an empty or all-blank query matches every field).
bool field_matches(const FieldInfo& field, std::string_view query);

}  // namespace furlab
