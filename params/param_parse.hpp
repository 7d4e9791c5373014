// param_parse.hpp: text to parameter values through the field table, for
// `--set key=value` (and any other plain-text source). Strict: a value must have
// the field's type and lie in its range; errors say what was expected.
#pragma once

#include "params/fur_params.hpp"

#include <string>
#include <string_view>

namespace furlab {

struct ParseResult {
    bool ok = true;
    std::string error;  // one line: names the key, the value and what was expected
};

// Parses "key=value" and stores the value in `p`; `p` is untouched on error. The key
// is a setting path (params/coats.hpp): "coats.1.length" sets coat 1's, "length" every
// coat's, a look-level key ("shells", "model") the look's.
ParseResult apply_assignment(Look& p, std::string_view assignment);

// Parses `value` for `field` and stores it in `p` (a coat's setting in coat `coat`);
// `p` is untouched on error.
ParseResult apply_value(Look& p, const FieldInfo& field, std::string_view value, int coat = 0);

// Stores a file path in a field that takes one (`model`); fails for any other field.
// Whether the file loads is the renderer's business.
ParseResult apply_path(Look& p, const FieldInfo& field, std::string_view path);

// "an integer in 1..256", "one of sphere|teapot", "three numbers r,g,b in 0..1"
std::string expected_text(const FieldInfo& field);

}  // namespace furlab
