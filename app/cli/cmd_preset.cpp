// cmd_preset.cpp: `furlab preset check FILE...` (every problem as FILE: /json/path:
// message; exit 0 when every file loads, warnings included, unless --strict) and
// `furlab preset thumbnail FILE...` (re-renders NAME.png beside each preset, the
// picture the look-regression test compares with) and `furlab preset upgrade FILE...`
// (rewrites older presets in the current version, atomically).
#include "app/cli/cli_args.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/headless.hpp"
#include "io/printable.hpp"
#include "live/shader_folders.hpp"
#include "presets/preset.hpp"
#include "assets/image_io.hpp"
#include "geometry/mesh_worker.hpp"

#include <filesystem>

namespace furlab::cli {

namespace {
const char* kHelp =
    "usage: furlab preset check [--strict] FILE...\n"
    "       furlab preset thumbnail FILE...\n"
    "       furlab preset upgrade FILE...\n"
    "       furlab preset schema\n"
    "check      load each preset, import its model (in the import worker) and read its\n"
    "           maps, and print every problem as FILE: /json/path: message;\n"
    "           exit 0 when all load (warnings allowed unless --strict), 1 otherwise\n"
    "thumbnail  render each preset at 320x240 to NAME.png beside it\n"
    "upgrade    rewrite each preset of an older version (1: one coat, every setting in\n"
    "           /params) as the current one, in place and atomically; files that do not\n"
    "           load, or are current already, are left as they are\n"
    "schema     print the JSON Schema of the format (presets/preset.schema.json)\n";
}

// The thumbnail of a preset: what the library's look-regression test renders too.
constexpr int kThumbWidth = 320, kThumbHeight = 240;

std::string thumbnail_path(const std::string& preset_path) {
    return std::filesystem::path(preset_path).replace_extension(".png").string();
}

int cmd_preset(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
        (args.empty() ? err : out) << kHelp;
        return args.empty() ? kUsage : kOk;
    }
    const std::string& sub = args[0];
    bool strict = false;
    std::vector<std::string> files;
    for (size_t i = 1; i < args.size(); ++i) {
        if (args[i] == "--strict" && sub == "check") strict = true;
        else if (args[i].rfind("--", 0) == 0) {
            err << "furlab preset: unknown option '" << args[i] << "'\n";
            return kUsage;
        } else files.push_back(args[i]);
    }
    if (files.empty() && sub != "schema") {
        err << "furlab preset " << sub << ": no FILE given\n" << kHelp;
        return kUsage;
    }
    if (sub == "schema") {
        out << preset_schema_json();
        return kOk;
    }
    if (sub == "check") {
        int rc = kOk;
        for (const std::string& f : files) {
            PresetLoad load = load_preset_file(f);
            // Every line through printable(): a file name (or a path in the preset)
            // holding ESC or BEL must not drive the terminal. The loader's messages
            // are escaped already; escaping again changes nothing.
            const std::string name = printable(f);
            if (load.ok && !shader_folder_exists(load.preset.shaders, user_shader_root()))
                load.warnings.push_back(f + ": /shaders: the shader folder \"" + load.preset.shaders +
                                        "\" it was made with is not here (" + user_shader_root().string() +
                                        "); it draws with the shaders in use");
            for (const std::string& w : load.warnings) out << printable(w) << (strict ? "" : " (warning)") << "\n";
            for (const std::string& e : load.errors) out << printable(e) << "\n";
            // A model or map file the preset names must be there and load: the mesh
            // through the import worker (a file that crashes assimp was called "ok"),
            // an image judged from its header, then decoded.
            const std::vector<OutsidePath> paths = load.ok ? all_preset_paths(load.preset.params) : std::vector<OutsidePath>{};
            for (const OutsidePath& file : paths) {
                const std::string* path = &file.path;
                std::string why;
                if (!std::filesystem::is_regular_file(*path)) why = printable(*path) + ": no such file";
                else if (file.key == "model") {
                    ImportDetails details;
                    if (!import_mesh(*path, why, {}, &details)) why = printable(why);
                    for (const std::string& w : details.warnings) {
                        out << name << ": " << file.pointer << ": " << printable(w) << (strict ? "" : " (warning)") << "\n";
                        load.warnings.push_back(w);
                    }
                } else if (!read_image(*path, why)) {
                    why = printable(why);
                } else {
                    why.clear();
                }
                if (why.empty()) continue;
                out << name << ": " << (load.version == 1 ? "/params/" + file.key : file.pointer) << ": " << why << "\n";
                load.ok = false;
            }
            if (!load.ok || (strict && !load.warnings.empty())) rc = kBadInput;
            else if (load.warnings.empty()) out << name << ": ok\n";
        }
        return rc;
    }
    if (sub == "upgrade") {
        int rc = kOk;
        for (const std::string& f : files) {
            const std::string name = printable(f);
            PresetLoad load = load_preset_file(f);
            for (const std::string& e : load.errors) err << printable(e) << "\n";
            if (!load.ok) {
                rc = kBadInput;
                continue;
            }
            if (load.version >= kPresetVersion) {
                out << name << ": already version " << load.version << "\n";
                continue;
            }
            // What the old file held and the new one cannot (unknown keys) is said, not kept.
            for (const std::string& w : load.warnings) out << printable(w) << " (not kept)\n";
            std::string error;
            if (!save_preset_file(f, load.preset, error)) {
                err << "furlab preset upgrade: " << printable(error) << "\n";
                rc = kBadInput;
                continue;
            }
            out << name << ": version " << load.version << " -> " << kPresetVersion << "\n";
        }
        return rc;
    }
    if (sub == "thumbnail") {
        // Never write over an input: "fox.png" as a preset has itself as its thumbnail,
        // and "a.json" would overwrite a preset given as "a.png". Checked for every file
        // before anything is rendered.
        for (const std::string& f : files) {
            for (const std::string& input : files) {
                if (!same_file(thumbnail_path(f), input)) continue;
                err << "furlab preset thumbnail: " << printable(f) << ": its thumbnail " << printable(thumbnail_path(f))
                    << (input == f ? " is the preset itself" : " is the input " + printable(input))
                    << "; rename the preset to end in .json\n";
                return kBadInput;
            }
        }
        Options opts;
        opts.width = kThumbWidth;
        opts.height = kThumbHeight;
        Headless h;
        int rc = open_headless(opts, "preset", h, err);
        if (rc != kOk) return rc;
        for (const std::string& f : files) {
            PresetLoad load = load_preset_file(f);
            for (const std::string& e : load.errors) err << printable(e) << "\n";
            if (!load.ok) return kBadInput;
            const Look& p = load.preset.params;
            // Its model and maps (a groomed look's comb), as `render --preset` reads them.
            if (const std::string e = h.assets.prepare(p); !e.empty()) {
                err << "furlab preset: " << printable(e) << "\n";
                return kBadInput;
            }
            h.renderer->draw(p, h.renderer->default_camera(p, static_cast<float>(kThumbWidth) / kThumbHeight), 0.0,
                             h.target);
            std::string png = thumbnail_path(f), e;
            if (!write_png(png, h.target.read_pixels(), e)) {
                err << "furlab preset: " << printable(e) << "\n";
                return kBadInput;
            }
            out << "wrote " << printable(png) << "\n";
        }
        return kOk;
    }
    err << "furlab preset: unknown subcommand '" << sub << "'\n" << kHelp;
    return kUsage;
}

}  // namespace furlab::cli
