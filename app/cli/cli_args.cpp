// cli_args.cpp: option parsing shared by the commands (see header).
#include "app/cli/cli_args.hpp"

#include "io/printable.hpp"
#include "params/coats.hpp"
#include "presets/preset.hpp"
#include "params/param_parse.hpp"

#include <charconv>
#include <filesystem>
#include <algorithm>
#include <cmath>

namespace furlab::cli {
namespace {

bool parse_int(const std::string& s, int& out) {
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size();
}

bool parse_size(const std::string& s, int& w, int& h) {
    size_t x = s.find('x');
    if (x == std::string::npos) return false;
    return parse_int(s.substr(0, x), w) && parse_int(s.substr(x + 1), h);
}

// "1.5,-2,3" as numbers, each finite; false on anything else (an empty part, a word).
bool parse_number_list(const std::string& value, std::vector<double>& out) {
    out.clear();
    size_t at = 0;
    while (true) {
        const size_t comma = std::min(value.find(',', at), value.size());
        double d = 0;
        const char* first = value.data() + at;
        while (first < value.data() + comma && *first == ' ') ++first;
        auto [end, ec] = std::from_chars(first, value.data() + comma, d);
        if (ec != std::errc() || end != value.data() + comma || !std::isfinite(d)) return false;
        out.push_back(d);
        if (comma == value.size()) return true;
        at = comma + 1;
    }
}
}  // namespace

int parse_options(const std::vector<std::string>& args, const std::set<std::string>& allowed,
                  const std::string& command, Options& o, std::ostream& err) {
    const std::string prefix = "furlab " + command + ": ";
    // The editor is furlab with no command: its help is `furlab --help-editor`.
    const std::string help = command == "editor" ? "furlab --help-editor" : "furlab " + command + " --help";
    for (size_t i = 0; i < args.size() && allowed.count("--preset"); ++i) {
        // Both spellings: "--preset FILE" and "--preset=FILE".
        if (args[i] == "--preset" && i + 1 < args.size()) o.preset = args[i + 1];
        else if (args[i].rfind("--preset=", 0) == 0) o.preset = args[i].substr(9);
        else continue;
        if (o.preset.empty()) {
            err << prefix << "--preset: expected a file name\n";
            return kBadInput;
        }
        PresetLoad load = load_preset_file(o.preset, o.params);
        // Escaped again where printed (a no-op on the loader's own escaped names).
        for (const std::string& w : load.warnings) err << prefix << "warning: " << printable(w) << "\n";
        for (const std::string& e : load.errors) err << prefix << printable(e) << "\n";
        if (!load.ok) return kBadInput;
        o.params = load.preset.params;
        o.preset_files.clear();
        for (const FieldInfo& f : fields())
            if (const std::string* path = file_path_of(f, o.params)) o.preset_files[std::string(f.key)] = *path;
    }
    for (size_t i = 0; i < args.size(); ++i) {
        std::string a = args[i];
        std::string value;
        bool has_inline = false;
        // Accept both "--size 640x480" and "--size=640x480" (and "--set=key=value":
        // the option ends at the first '=').
        if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) {
            value = a.substr(a.find('=') + 1);
            a = a.substr(0, a.find('='));
            has_inline = true;
        }
        const bool flag = a == "--help" || a == "-h" || a == "--json" || a == "--reload";
        if (flag && has_inline) {
            // A flag has no value; "--json=false" must not silently mean --json.
            err << prefix << "option '" << a << "' takes no value, got '" << args[i] << "'; see '" << help << "'\n";
            return kUsage;
        }
        if (a == "--help" || a == "-h") {
            o.help = true;
            continue;
        }
        if (!allowed.count(a)) {
            err << prefix << "unknown option '" << args[i] << "'; see '" << help << "'\n";
            return kUsage;
        }
        if (a == "--json" || a == "--reload") {
            (a == "--json" ? o.json : o.reload) = true;
            continue;
        }
        if (!has_inline) {
            if (i + 1 >= args.size()) {
                err << prefix << "option '" << a << "' needs a value; see '" << help << "'\n";
                return kUsage;
            }
            value = args[++i];
        }
        if (a == "--preset") {
            // Applied above.
        } else if (a == "--set") {
            ParseResult r = apply_assignment(o.params, value);
            if (!r.ok) {
                err << prefix << r.error << "\n";
                return kBadInput;
            }
        } else if (a == "--coats") {
            // The look as N coats: coats it lacks are added as default coats (named by
            // their place), coats beyond N removed; --set coats.N.key=... then tunes them.
            int n = 0;
            auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
            if (ec != std::errc() || end != value.data() + value.size() || n < 1 || n > kMaxCoats) {
                err << prefix << "--coats: expected a number of coats in 1.." << kMaxCoats << ", got '" << value << "'\n";
                return kBadInput;
            }
            while (coat_count(o.params) > n) remove_coat(o.params, coat_count(o.params) - 1);
            while (coat_count(o.params) < n) {
                Coat coat;
                coat.name = "coat " + std::to_string(coat_count(o.params) + 1);
                insert_coat(o.params, coat_count(o.params), coat);
            }
        } else if (a == "--model") {
            ParseResult r = apply_value(o.params, *find_field("model"), value);
            if (!r.ok) {
                err << prefix << "--model: expected sphere, teapot or a mesh file's path, got '" << value << "'\n";
                return kBadInput;
            }
        } else if (a == "--size") {
            int w = 0, h = 0;
            if (!parse_size(value, w, h) || w < 1 || h < 1 || w > 8192 || h > 8192) {
                err << prefix << "--size: expected WIDTHxHEIGHT with each in 1..8192, got '" << value << "'\n";
                return kBadInput;
            }
            o.width = w;
            o.height = h;
        } else if (a == "--animation") {
            if (value.empty()) {
                err << prefix << "--animation: expected a clip's name or number (furlab model FILE lists them)\n";
                return kBadInput;
            }
            o.animation = value;
        } else if (a == "--time") {
            double t = 0;
            auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), t);
            if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(t)) {
                err << prefix << "--time: expected a number of seconds, got '" << value << "'\n";
                return kBadInput;
            }
            o.time = t;
        } else if (a == "--frames") {
            int n = 0;
            if (!parse_int(value, n) || n < 1 || n > 100000) {
                err << prefix << "--frames: expected an integer in 1..100000, got '" << value << "'\n";
                return kBadInput;
            }
            o.frames = n;
            o.has_frames = true;
        } else if (a == "--fps" || a == "--turntable") {
            double v = 0;
            auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
            const bool fps = a == "--fps";
            if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(v) ||
                (fps && !(v > 0.0 && v <= 240.0)) || (!fps && std::abs(v) > 36000.0)) {
                err << prefix << a
                    << (fps ? ": expected frames per second, more than 0 and at most 240, got '"
                            : ": expected degrees to turn over the frames (-36000..36000), got '")
                    << value << "'\n";
                return kBadInput;
            }
            if (fps) {
                o.fps = v;
                o.has_fps = true;
            } else {
                o.turntable = true;
                o.turntable_deg = v;
            }
        } else if (a == "--view") {
            std::vector<double> v;
            const bool ok = parse_number_list(value, v) && (v.size() == 2 || v.size() == 3) && v[1] >= -89.0 &&
                            v[1] <= 89.0 && std::abs(v[0]) <= 1e6 && (v.size() == 2 || (v[2] >= 0.01 && v[2] <= 1e4));
            if (!ok) {
                err << prefix << "--view: expected YAW,PITCH[,DISTANCE] in degrees with pitch in -89..89 (and a distance "
                    << "in 0.01..10000), got '" << value << "'\n";
                return kBadInput;
            }
            o.has_view = true;
            o.view_yaw_deg = static_cast<float>(v[0]);
            o.view_pitch_deg = static_cast<float>(v[1]);
            o.view_distance = v.size() == 3 ? static_cast<float>(v[2]) : 0.0f;
        } else if (a == "--target") {
            std::vector<double> v;
            if (!parse_number_list(value, v) || v.size() != 3 || std::abs(v[0]) > 1e4 || std::abs(v[1]) > 1e4 ||
                std::abs(v[2]) > 1e4) {
                err << prefix << "--target: expected X,Y,Z (the point the camera looks at), each in -10000..10000, got '"
                    << value << "'\n";
                return kBadInput;
            }
            o.has_target = true;
            o.view_target = glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
        } else if (a == "--shaders") {
            o.shader_dir = value;
        } else if (a == "--out") {
            if (value.empty()) {
                err << prefix << "--out: expected a file name\n";
                return kBadInput;
            }
            // Said before any work, in the option's words (the atomic writer would only
            // see its rename fail).
            std::error_code ec;
            if (std::filesystem::is_directory(value, ec)) {
                err << prefix << "--out: " << value << " is a directory\n";
                return kBadInput;
            }
            o.out = value;
        }
    }
    // Never write over an input: "--preset look.json --out look.json" would replace
    // the preset with a picture.
    if (!o.out.empty() && !o.preset.empty() && same_file(o.out, o.preset)) {
        err << prefix << "--out: " << o.out << " is the --preset file; choose another name\n";
        return kBadInput;
    }
    return kOk;
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (std::filesystem::equivalent(a, b, ec)) return true;
    // One of them may not exist yet: compare the names as they would resolve.
    const auto ca = std::filesystem::weakly_canonical(a, ec);
    if (ec) return false;
    const auto cb = std::filesystem::weakly_canonical(b, ec);
    return !ec && ca == cb;
}

}  // namespace furlab::cli
