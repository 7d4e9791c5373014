// groom_files.cpp: the painted maps' fields and files (see header).
#include "groom/groom_files.hpp"

#include "assets/image_io.hpp"

#include <optional>

namespace furlab {

std::string& groom_map_field(Look& look, GroomMap m, int coat) {
    Coat& c = look.coats[static_cast<size_t>(coat)];
    switch (m) {
    case GroomMap::comb: return look.scene.comb_map;
    case GroomMap::length: return c.length_map;
    case GroomMap::density: return c.density_map;
    case GroomMap::color: break;
    }
    return c.color_map;
}

const std::string& groom_map_field(const Look& look, GroomMap m, int coat) {
    return groom_map_field(const_cast<Look&>(look), m, coat);
}

std::string groom_map_key(GroomMap m, int coat) {
    const std::string field = std::string(groom_map_name(m)) + "_map";
    return m == GroomMap::comb || coat == 0 ? field : "coats." + std::to_string(coat) + "." + field;
}

bool load_groom_map(const std::string& path, int& size, Image& img, std::string& error) {
    std::optional<Image> read = read_image(path, error);
    if (!read) return false;
    if (read->width != read->height) {
        error = path + ": " + std::to_string(read->width) + "x" + std::to_string(read->height) +
                " is not square; the groom paints square maps";
        return false;
    }
    if (size > 0 && read->width != size) {
        error = path + ": " + std::to_string(read->width) + " a side, where the look's other maps are " +
                std::to_string(size);
        return false;
    }
    size = read->width;
    img = std::move(*read);
    return true;
}

std::string groom_map_file(const std::string& stem, GroomMap m, int coat) {
    return stem + (coat > 0 && m != GroomMap::comb ? ".coat" + std::to_string(coat) : "") + "." + groom_map_name(m) +
           ".png";
}

}  // namespace furlab
