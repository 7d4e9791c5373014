// coats.hpp: a look is a stack of coats (an undercoat, guard hairs above it), each
// with its own values of the Scope::coat fields; the scene, motion and view are the
// look's. FurParams holds the first coat inline and the others in extra_coats (see
// fur_params.hpp): a one-coat look is exactly the FurParams of before coats. This
// file is the one place that knows that layout: the settings a coat draws with, the
// edits of the stack (add, remove, move), the templates, and the comparisons over
// every coat. Not here: how coats are drawn (the renderer composites them by height)
// or saved (presets/).
#pragma once

#include "params/fur_params.hpp"

#include <string>
#include <string_view>

namespace furlab {

constexpr int kMaxCoats = 4;

int coat_count(const FurParams& look);
// Where coat `i`'s values live: the look itself for 0, else extra_coats[i - 1].
FurParams& coat_holder(FurParams& look, int i);
const FurParams& coat_holder(const FurParams& look, int i);
// The settings coat `i` draws with: the look's scene, motion and view, and coat i's
// coat fields, name and visibility; no extra coats.
FurParams coat_params(const FurParams& look, int i);
// Stores the coat fields, name and visibility of `coat` as coat `i` of `look`.
void store_coat(FurParams& look, int i, const FurParams& coat);
// Copies the Scope::coat fields (and name, visibility) of `from` into `to`.
void copy_coat_fields(FurParams& to, const FurParams& from);

// Stack edits; each keeps 1..kMaxCoats coats (false, nothing changed, when it would not).
bool insert_coat(FurParams& look, int at, const FurParams& coat);
bool remove_coat(FurParams& look, int i);
bool move_coat(FurParams& look, int from, int to);

// The coats a new one can start from, beside a copy of an existing coat.
enum class CoatTemplate { undercoat, guard_hairs };
// A coat for `look`, made from its coat `like` (colours, lighting model): an undercoat
// is short, dense, soft and matte; guard hairs are long, sparse, thin and glossy.
FurParams coat_template(const FurParams& look, int like, CoatTemplate kind);
// A name for a new coat that no coat of `look` has yet ("guard hairs", "guard hairs 2").
std::string unused_coat_name(const FurParams& look, std::string_view wanted);

// How far the fur reaches above the skin: the longest visible coat's length (the
// first coat's when none is visible), for framing, clipping and the post passes.
float fur_reach(const FurParams& look);
// Whether coat `i` has any fur to draw (visible, longer than nothing).
bool coat_draws(const FurParams& look, int i);

// The field of a setting path: "length" (every coat's), "coats.1.length" (coat 1's),
// or a look-level key. `coat` is set to the coat index for a coats.N. path, else -1.
// nullptr when the key is unknown; `error` then says why ("coats.7: there are 2 coats").
const FieldInfo* find_setting(const FurParams& look, std::string_view path, int& coat, std::string& error);
// The coat part of a setting path: "coats.1.x" gives coat 1 and `rest` "x"; a path
// without it gives coat -1 and `rest` the whole path. False, with `error`, when it
// names no coat of `look`.
bool split_coat_path(const FurParams& look, std::string_view path, int& coat, std::string_view& rest,
                     std::string& error);
// The JSON pointer of a field in a version 2 preset: "/coats/1/length", "/view/shells".
std::string json_pointer(const FieldInfo& field, int coat);

}  // namespace furlab
