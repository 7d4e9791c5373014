// cmd_groom.cpp: `furlab groom --preset P.json --strokes S.json --out Q.json`: applies
// grooming strokes headless (groom/strokes.hpp) and writes the new preset with its
// maps beside it (Q.comb.png, Q.length.png, ..., a coat past the first as
// Q.coat1.length.png) through the atomic writer, named relative to Q. The maps start
// from the ones the preset names (painting goes on from them), else neutral. Not here:
// the brushes (groom/brush.cpp) or drawing (`furlab render --preset Q.json`).
#include "app/cli/cli_args.hpp"
#include "app/cli/commands.hpp"
#include "assets/image_io.hpp"
#include "geometry/mesh_worker.hpp"
#include "groom/groom_files.hpp"
#include "groom/strokes.hpp"
#include "io/file_read.hpp"
#include "params/coats.hpp"
#include "presets/preset.hpp"

#include <filesystem>
#include <optional>

namespace furlab::cli {

namespace {
const char* kHelp =
    "usage: furlab groom [--preset P.json] [--model M] --strokes S.json --out Q.json [--map-size N]\n"
    "                    [--set key=value ...]\n"
    "Applies grooming strokes to a look and writes it as Q.json, its painted maps beside\n"
    "it (Q.comb.png for the comb, Q.length.png, Q.density.png, Q.color.png for the\n"
    "first coat, Q.coat1.length.png ... for the others).\n"
    "  --strokes  a JSON array of strokes, each {\"brush\": \"comb\", \"radius\": 0.15,\n"
    "             \"strength\": 1.0, \"points\": [[x, y, z], ...]} (brushes: comb, length,\n"
    "             cut, density, color, puff, smooth, erase; optional mirror_x, color,\n"
    "             value, coat, invert, map); points in the model's space, radius 1;\n"
    "             or {\"fill\": \"curvature\", \"map\": \"length\", \"low\": 1, \"high\": 0.4}\n"
    "             (fills: height, facing_up, facing_down, curvature, distance)\n"
    "  --map-size the side of new maps in texels (default: the look's groom_map_size,\n"
    "             1024); maps the look already names are painted at their own size,\n"
    "             which must be square\n"
    "Exit 1 with 'FILE: /N/key: what is wrong' for a bad strokes file or map.\n";

}  // namespace

int cmd_groom(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    std::string strokes_file;
    int map_size = 0;
    std::vector<std::string> rest;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if ((a == "--strokes" || a == "--map-size") && i + 1 >= args.size()) {
            err << "furlab groom: " << a << " needs a value\n";
            return kUsage;
        }
        if (a == "--strokes") strokes_file = args[++i];
        else if (a == "--map-size") {
            const std::string& v = args[++i];
            try {
                size_t used = 0;
                map_size = std::stoi(v, &used);
                if (used != v.size() || map_size < 16 || map_size > 8192) throw std::out_of_range(v);
            } catch (const std::exception&) {
                err << "furlab groom: --map-size: expected an integer in 16..8192, got '" << v << "'\n";
                return kBadInput;
            }
        } else rest.push_back(a);
    }
    Options opts;
    int rc = parse_options(rest, {"--preset", "--model", "--set", "--out"}, "groom", opts, err);
    if (rc != kOk) return rc;
    if (opts.help) {
        out << kHelp;
        return kOk;
    }
    if (strokes_file.empty() || opts.out.empty()) {
        err << "furlab groom: name the strokes (--strokes S.json) and the new preset (--out Q.json)\n" << kHelp;
        return kUsage;
    }
    std::string error;
    std::optional<std::string> text = read_text(strokes_file, kStrokesMaxBytes, error);
    std::vector<Stroke> strokes;
    if (!text || !parse_strokes(*text, strokes_file, strokes, error)) {
        err << "furlab groom: " << error << "\n";
        return kBadInput;
    }
    Look& look = opts.params;
    std::optional<Mesh> mesh;
    if (look.scene.model == Model::sphere) mesh = make_sphere();
    else if (look.scene.model == Model::teapot) mesh = make_teapot();
    else mesh = import_mesh(look.scene.model_path, error);
    if (!mesh) {
        err << "furlab groom: " << error << "\n";
        return kBadInput;
    }
    // Each coat's maps (the comb is the scene's: painted once, in coat 0's set).
    const int coats = coat_count(look);
    int size = map_size;
    std::vector<GroomMaps> maps(static_cast<size_t>(coats));
    for (int c = 0; c < coats; ++c)
        for (GroomMap m : kGroomMaps) {
            if (m == GroomMap::comb && c > 0) continue;
            const std::string& path = groom_map_field(look, m, c);
            if (!path.empty() && !load_groom_map(path, size, maps[static_cast<size_t>(c)].of(m), error)) {
                err << "furlab groom: " << error << "\n";
                return kBadInput;
            }
        }
    if (size <= 0) size = look.scene.groom_map_size;
    for (GroomMaps& m : maps) m.size = size;
    const TexelSurface surface(*mesh, size);
    if (surface.overlapping() > 0)
        err << "furlab groom: warning: " << surface.overlapping() << " texels are covered twice (overlapping or "
            << "mirrored UVs): a stroke there paints two places\n";
    for (const Stroke& s : strokes) {
        if (s.coat >= coats) {
            err << "furlab groom: " << strokes_file << ": a stroke for coat " << s.coat << ", of a look of " << coats
                << (coats == 1 ? " coat\n" : " coats\n");
            return kBadInput;
        }
        const bool comb = s.target() == GroomMap::comb;
        for (int c = 0; c < coats; ++c)
            if ((comb && c == 0) || (!comb && (s.coat < 0 || s.coat == c))) apply_stroke(maps[static_cast<size_t>(c)], surface, s);
    }
    // The maps painted (or loaded), beside the new preset, named after it.
    const std::filesystem::path target(opts.out);
    const std::string stem = (target.parent_path() / target.stem()).string();
    int written = 0;
    for (int c = 0; c < coats; ++c)
        for (GroomMap m : kGroomMaps) {
            const Image& img = maps[static_cast<size_t>(c)].of(m);
            if (img.rgba.empty()) continue;
            const std::string file = groom_map_file(stem, m, c);
            if (!write_png(file, img, error)) {
                err << "furlab groom: " << error << "\n";
                return kBadInput;
            }
            groom_map_field(look, m, c) = std::filesystem::absolute(file).string();
            ++written;
        }
    // The look keeps its name, description and shader folder; a look from --set alone
    // is named after its file.
    Preset preset;
    if (!opts.preset.empty())
        if (PresetLoad l = load_preset_file(opts.preset); l.ok) {
            preset.name = l.preset.name;
            preset.description = l.preset.description;
            preset.shaders = l.preset.shaders;
        }
    if (preset.name.empty()) preset.name = target.stem().string();
    preset.params = look;
    if (!save_preset_file(opts.out, preset, error)) {
        err << "furlab groom: " << error << "\n";
        return kBadInput;
    }
    out << "wrote " << opts.out << " and " << written << (written == 1 ? " map" : " maps") << " (" << size << "x"
        << size << ", " << strokes.size() << (strokes.size() == 1 ? " stroke)\n" : " strokes)\n");
    return kOk;
}

}  // namespace furlab::cli
