// coats.hpp: a look is a stack of coats (an undercoat, guard hairs above it), each a
// Coat (fur_params.hpp); the scene, motion and view are the look's. This file holds
// what works on the stack: the settings a coat draws with, the edits of the stack
// (add, remove, move, each keeping 1..kMaxCoats coats), the templates, setting paths
// (coats.1.length), and the comparisons over every coat. Not here: how coats are drawn (the renderer composites them by height)
// or saved (presets/).
#pragma once

#include "params/fur_params.hpp"

#include <string>
#include <string_view>

namespace furlab {

constexpr int kMaxCoats = 4;

int coat_count(const Look& look);
// Coat `i` of `look` (the first for a negative `i`); throws out_of_range past the last.
Coat& coat_holder(Look& look, int i);
const Coat& coat_holder(const Look& look, int i);
// The look coat `i` draws with: the look's scene, motion and view, and that one coat.
Look coat_params(const Look& look, int i);
// Stores `coat` as coat `i` of `look`.
void store_coat(Look& look, int i, const Coat& coat);

// Stack edits; each keeps 1..kMaxCoats coats (false, nothing changed, when it would not).
bool insert_coat(Look& look, int at, const Coat& coat);
bool remove_coat(Look& look, int i);
bool move_coat(Look& look, int from, int to);

// The coats a new one can start from, beside a copy of an existing coat.
enum class CoatTemplate { undercoat, guard_hairs };
// A coat for `look`, made from its coat `like` (colours, lighting model): an undercoat
// is short, dense, soft and matte; guard hairs are long, sparse, thin and glossy.
Coat coat_template(const Look& look, int like, CoatTemplate kind);
// A name for a new coat that no coat of `look` has yet ("guard hairs", "guard hairs 2").
std::string unused_coat_name(const Look& look, std::string_view wanted);

// How far the fur reaches above the skin: the longest visible coat's length (the
// first coat's when none is visible), for framing, clipping and the post passes.
float fur_reach(const Look& look);
// Whether coat `i` has any fur to draw (visible, longer than nothing).
bool coat_draws(const Look& look, int i);

// The field of a setting path: "length" (every coat's), "coats.1.length" (coat 1's),
// or a look-level key. `coat` is set to the coat index for a coats.N. path, else -1.
// nullptr when the key is unknown; `error` then says why ("coats.7: there are 2 coats").
const FieldInfo* find_setting(const Look& look, std::string_view path, int& coat, std::string& error);
// The coat part of a setting path: "coats.1.x" gives coat 1 and `rest` "x"; a path
// without it gives coat -1 and `rest` the whole path. False, with `error`, when it
// names no coat of `look`.
bool split_coat_path(const Look& look, std::string_view path, int& coat, std::string_view& rest,
                     std::string& error);
// The JSON pointer of a field in a version 2 preset: "/coats/1/length", "/view/shells".
std::string json_pointer(const FieldInfo& field, int coat);

}  // namespace furlab
