// number_format.hpp: the one number formatter of furlab. Messages, ranges, the
// `params` listing and `--set` text use the brief form (printf's %g: six significant
// digits); presets use the exact forms (the shortest text that reads back as the
// same float or double). Not a parser: reading numbers back is param_parse's job.
#pragma once

#include <string>

namespace furlab {

enum class NumberStyle {
    brief,         // "%g": 0.36, 1e+06, 250 (what people read; docs/parameters.md shows it)
    exact_float,   // shortest round-trip text of the value as a float: 0.36, not 0.360000014
    exact_double,  // shortest round-trip text of the value as a double
};

// Non-finite values come out as "inf", "-inf" or "nan" in every style; writers of
// JSON must refuse them before formatting (JSON has no such numbers).
std::string format_number(double v, NumberStyle style = NumberStyle::brief);

}  // namespace furlab
