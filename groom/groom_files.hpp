// groom_files.hpp: a look's painted maps as files: which map field each groom map is
// (the comb is the scene's, shared by the coats; length, density and colour each
// coat's), reading a map a field names to paint on (square, one size for all), and
// writing the maps beside a preset as NAME.comb.png, NAME.length.png, and for a coat
// past the first NAME.coat1.length.png, through the atomic writer. Shared by
// `furlab groom` and the editor's Groom mode. Not here: painting (brush.hpp).
#pragma once

#include "groom/brush.hpp"
#include "params/fur_params.hpp"

#include <string>

namespace furlab {

inline constexpr GroomMap kGroomMaps[] = {GroomMap::comb, GroomMap::length, GroomMap::density, GroomMap::color};

// The field that holds groom map `m` of coat `coat` (the comb: the scene's, whatever
// the coat).
std::string& groom_map_field(Look& look, GroomMap m, int coat);
const std::string& groom_map_field(const Look& look, GroomMap m, int coat);
// The field's key as the panel and --set name it ("comb_map", "coats.1.length_map").
std::string groom_map_key(GroomMap m, int coat);

// Reads the map file `path` to paint on into `img` (top row first, as files are);
// false with "FILE: what is wrong" when it does not read, is not square, or is not
// `size` a side where size > 0 (size is set to its side when 0).
bool load_groom_map(const std::string& path, int& size, Image& img, std::string& error);

// The file groom map `m` of coat `coat` is saved in beside a preset whose path without
// ".json" is `stem`.
std::string groom_map_file(const std::string& stem, GroomMap m, int coat);

}  // namespace furlab
