// printable.hpp: text from outside (file names, preset names, paths inside presets)
// made safe to print on a terminal or in the status line. A name holding ESC or BEL
// could otherwise drive the terminal it is printed on (recolour it, retitle the
// window, ring it, move the cursor over earlier lines). Not a quoting for shells or
// JSON, and not a check of what may be read: only what is shown.
#pragma once

#include <string>
#include <string_view>

namespace furlab {

// `text` with every control byte (below 0x20, and 0x7f) written as \xHH, e.g. ESC as
// "\x1b", a newline as "\x0a". Every other byte stays as it is, so UTF-8 names
// ("Fuchs-Öl.json") read as they are. A backslash is kept too: the result is for eyes,
// not to be parsed back, and printable(printable(s)) == printable(s), so a message
// made of printable parts may be passed through again where it is printed.
std::string printable(std::string_view text);

}  // namespace furlab
