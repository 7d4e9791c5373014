// cmd_model.cpp: `furlab model FILE`: what the fur sees of a mesh before it is drawn:
// its size after import, and how visible its UV seams are (geometry/uv_seams.hpp):
// where the strand pattern breaks and where strands change size. For an artist
// wondering about a line across the fur, and for the seam figures in
// docs/models-and-maps.md.
// With --out, it also writes the mesh's UV layout as a PNG (renderer/uv_layout.hpp),
// to paint maps on in another program, and how much of a groom's map its UVs cover
// (texels covered twice would be painted in two places at once).
// Not here: drawing (`furlab render --model FILE`), or changing the mesh.
#include "app/cli/cli_args.hpp"
#include "app/cli/commands.hpp"
#include "assets/image_io.hpp"
#include "geometry/mesh_worker.hpp"
#include "renderer/uv_layout.hpp"
#include "geometry/uv_seams.hpp"
#include "groom/texel_surface.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace furlab::cli {

namespace {
const char* kHelp =
    "usage: furlab model FILE|sphere|teapot [--preset FILE] [--set frequency=F]\n"
    "                    [--out LAYOUT.png [--size WxH]]\n"
    "Imports a mesh as the fur does, lists its joints and clips (render --animation\n"
    "plays one), and says how its UV seams show in the fur:\n"
    "  seams     shared edges whose two faces have different texture coordinates\n"
    "  pattern   how much the strand pattern breaks across them: 0 runs on, 1 as\n"
    "            unrelated as two random places (at the preset's or --set frequency)\n"
    "  size      how much strands change size across them, and over the surface\n"
    "  --out     also write the UV layout (every face outlined over the texture,\n"
    "            t = 0 at the bottom as the maps are read) as a PNG: at --size, else\n"
    "            the size of the look's first map, else 2048x2048\n"
    "Exit 1 with 'FILE: what is wrong' when the file does not load.\n";

std::string fixed(double v, int digits) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}
// The UV layout at the size asked for (`sized`: --size was given), else the look's
// first map's.
int write_layout(const Mesh& mesh, const std::string& name, const Options& opts, bool sized, std::ostream& out,
                 std::ostream& err) {
    int map_w = 0, map_h = 0;
    std::string from = "no map";
    for (const std::string* map : {&opts.params.coats[0].density_map, &opts.params.coats[0].length_map, &opts.params.coats[0].color_map}) {
        if (sized || map->empty() || map_w > 0) continue;
        std::string error;
        if (std::optional<Image> img = read_image(*map, error)) {
            map_w = img->width;
            map_h = img->height;
            from = "the size of " + std::filesystem::path(*map).filename().string();
        } else {
            err << "furlab model: warning: " << error << "; the layout takes the default size\n";
        }
    }
    int w = opts.width, h = opts.height;
    if (!sized) uv_layout_size(map_w, map_h, w, h);
    else from = "--size";
    std::string error;
    if (!write_png(opts.out, uv_layout_image(mesh, w, h), error)) {
        err << "furlab model: " << error << "\n";
        return kBadInput;
    }
    out << "wrote " << opts.out << " (" << w << "x" << h << ", " << from << "): the UV layout of " << name << "\n";
    return kOk;
}

// The joints and the clips of a mesh that moves (geometry/skeleton.hpp).
void describe_skeleton(const Mesh& mesh, std::ostream& out) {
    const Skeleton& skeleton = mesh.skeleton;
    if (skeleton.empty()) {
        out << "  joints: none (it does not move)\n";
        return;
    }
    out << "  joints: " << skeleton.joints.size() << " (";
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
        if (j == 12) {
            out << ", and " << skeleton.joints.size() - j << " more";
            break;
        }
        out << (j ? ", " : "") << skeleton.joints[j].name;
    }
    out << ")\n";
    out << "  clips: " << skeleton.clips.size() << (skeleton.clips.empty() ? " (the skin holds its bind pose)" : "") << "\n";
    for (size_t c = 0; c < skeleton.clips.size(); ++c)
        out << "    " << c << ": \"" << skeleton.clips[c].name << "\", " << fixed(skeleton.clips[c].duration, 2) << " s, "
            << skeleton.clips[c].channels.size() << " channels\n";
}

}  // namespace

int cmd_model(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    std::string file;
    std::vector<std::string> rest;
    for (const std::string& a : args) {
        if (file.empty() && !a.empty() && a[0] != '-') file = a;
        else rest.push_back(a);
    }
    Options opts;
    int rc = parse_options(rest, {"--preset", "--set", "--out", "--size"}, "model", opts, err);
    if (rc != kOk) return rc;
    if (opts.help) {
        out << kHelp;
        return kOk;
    }
    if (file.empty()) {
        err << "furlab model: name a mesh file (or sphere, teapot)\n" << kHelp;
        return kUsage;
    }
    std::optional<Mesh> mesh;
    std::string error;
    if (file == "sphere") mesh = make_sphere();
    else if (file == "teapot") mesh = make_teapot();
    ImportDetails details;
    if (!mesh) mesh = import_mesh(file, error, {}, &details);
    for (const std::string& w : details.warnings) err << "furlab: warning: " << w << "\n";
    if (!mesh) {
        err << error << "\n";
        return kBadInput;
    }
    const std::string name = std::filesystem::path(file).filename().string();
    SeamReport s = measure_uv_seams(*mesh, opts.params.coats[0].frequency);
    out << name << ": " << mesh->triangle_count() << " triangles, " << mesh->vertices.size() << " vertices\n";
    out << "  seams: " << s.seam_edges << " of " << s.edges << " shared edges, "
        << fixed(100.0 * s.seam_length_fraction, 1) << "% of their length";
    if (s.pole_edges > 0) out << " (and " << s.pole_edges << " edges round poles, where any pattern converges)";
    out << "\n";
    if (s.seam_edges > 0) {
        out << "  pattern across seams: " << fixed(s.pattern_break, 2) << " (0 runs on, 1 unrelated); it runs on along "
            << fixed(100.0 * s.continuous_fraction, 0) << "% of their length\n";
        out << "  strand size across seams: " << fixed(s.size_jump_median, 2) << "x median, "
            << fixed(s.size_jump_p90, 2) << "x at the 90th percentile\n";
    }
    out << "  strand size over the surface: " << fixed(s.size_spread, 2)
        << "x from the 10th to the 90th percentile (by area)\n";
    // What a groom's brush would paint twice (groom/texel_surface.hpp), at the size of
    // the look's groom maps.
    const TexelSurface texels(*mesh, opts.params.scene.groom_map_size);
    out << "  UVs: " << fixed(100.0 * texels.covered_count() / (double(texels.size()) * texels.size()), 1)
        << "% of a " << texels.size() << "x" << texels.size() << " map covered";
    if (texels.overlapping() > 0)
        out << ", " << texels.overlapping() << " texels twice (overlapping or mirrored UVs: a groom's stroke there "
            << "paints two places)";
    out << "\n";
    describe_skeleton(*mesh, out);
    if (!opts.out.empty()) return write_layout(*mesh, name, opts, std::find(rest.begin(), rest.end(), "--size") != rest.end(),
                                               out, err);
    return kOk;
}

}  // namespace furlab::cli
