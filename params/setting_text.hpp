// setting_text.hpp: one setting of a look as the command line writes it: its value
// exact (a float that reads back as the same float, where format_value's brief %g
// would round it), its path (coats.1.length in a look of several coats), and the
// `--set` argument a shell takes as one word. What the editor's "Copy as --set" and
// the export dialog's command line are made of. Not the parser (param_parse.hpp).
#pragma once

#include "params/fur_params.hpp"

#include <string>

namespace furlab {

// The value of `f` (coat `coat`'s for a coat's setting) as apply_value reads it back
// to the same bits.
std::string exact_value(const FieldInfo& f, const Look& look, int coat = 0);
// The setting's path: its key for the look's settings and for a coat's in a one-coat
// look ("length" there means every coat, so the only one); "coats.N.key" otherwise.
std::string setting_path(const FieldInfo& f, const Look& look, int coat = 0);
// `text` as one word for a POSIX shell: as it is when it is plain, else in single
// quotes.
std::string shell_word(const std::string& text);
// "--set path=value", the value exact, quoted for a shell where it needs to be.
std::string set_argument(const FieldInfo& f, const Look& look, int coat = 0);

}  // namespace furlab
