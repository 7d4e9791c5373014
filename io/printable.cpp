// printable.cpp: control bytes escaped for printing (see header). No allocation beyond
// the result, so it is cheap enough for every message that names a file.
#include "io/printable.hpp"

namespace furlab {

std::string printable(std::string_view text) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto b = static_cast<unsigned char>(c);
        if (b >= 0x20 && b != 0x7f) {
            out += c;
            continue;
        }
        out += "\\x";
        out += kHex[b >> 4];
        out += kHex[b & 0xf];
    }
    return out;
}

}  // namespace furlab
