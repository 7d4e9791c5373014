// number_format.cpp: the one number formatter (see header).
#include "params/number_format.hpp"

#include <charconv>
#include <cstdio>

namespace furlab {

std::string format_number(double v, NumberStyle style) {
    char buf[64];
    if (style == NumberStyle::brief) {
        std::snprintf(buf, sizeof buf, "%g", v);
        return buf;
    }
    // 64 bytes hold any shortest double or float, so to_chars cannot run out of room;
    // to_string stays as the fallback the presets always had.
    auto [end, ec] = style == NumberStyle::exact_float
                         ? std::to_chars(buf, buf + sizeof buf, static_cast<float>(v))
                         : std::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

}  // namespace furlab
