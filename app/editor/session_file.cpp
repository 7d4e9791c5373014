// session_file.cpp: session.json, autosave.json and recent_models.json (see header),
// and the checks of their values when read: these files are ours, but anything may
// have written them (a crash mid-way through an older furlab, a hand edit, a copy
// from another machine), and a camera at NaN draws nothing with no word why.
#include "app/editor/session_file.hpp"

#include "io/atomic_file.hpp"
#include "io/file_read.hpp"
#include "io/printable.hpp"
#include "presets/preset.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <ctime>

namespace furlab {

namespace {
using Json = nlohmann::ordered_json;

Json look_json(const std::string& name, const Look& p) { return Json::parse(preset_to_json(Preset{name, "", p, ""})); }

// A value as the file has it, for a warning: short (a refused array may be huge) and
// printable (a string may hold anything; invalid UTF-8 is replaced, not thrown about).
std::string shown(const Json& v) {
    std::string s = v.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return printable(s);
}

// The session's camera, or the default one with a warning naming the first value
// refused: half a camera (a good yaw on a default distance) is no view anyone had.
Camera read_camera(const Json& j, std::vector<std::string>& warnings) {
    const Camera fallback;
    auto refuse = [&](const std::string& key, const std::string& what) {
        warnings.push_back(key + ": " + what + "; the default camera is used");
        return fallback;
    };
    if (!j.contains("camera") || !j["camera"].is_object())
        return refuse("camera", j.contains("camera") ? shown(j["camera"]) + " refused (expected an object)" : "missing");
    const Json& c = j["camera"];
    // Each number as a double first: 1e300 would be inf as a float and pass a check
    // made after the conversion only as inf.
    auto number = [&](const std::string& key, const Json& v, double lo, double hi, bool open_ends,
                      const std::string& expected, float& out) {
        const bool ok = v.is_number() && std::isfinite(v.get<double>()) &&
                        (open_ends ? v.get<double>() > lo && v.get<double>() < hi
                                   : v.get<double>() >= lo && v.get<double>() <= hi);
        if (!ok) {
            refuse("camera/" + key, shown(v) + " refused (expected " + expected + ")");
            return false;
        }
        out = static_cast<float>(v.get<double>());
        return true;
    };
    Camera cam;
    const struct {
        const char* key;
        double lo, hi;
        bool open_ends;
        const char* expected;
        float* out;
    } scalars[] = {
        {"distance", kMinCameraDistance, kMaxCameraDistance, false, "a distance of 0.001 to 10000", &cam.distance},
        {"yaw", -kMaxCameraYaw, kMaxCameraYaw, false, "an angle of -10000 to 10000 radians", &cam.yaw},
        {"pitch", -kMaxCameraPitch, kMaxCameraPitch, true, "an angle between -pi/2 and pi/2 radians", &cam.pitch},
    };
    for (const auto& s : scalars) {
        if (!c.contains(s.key)) return refuse(std::string("camera/") + s.key, "missing");
        if (!number(s.key, c[s.key], s.lo, s.hi, s.open_ends, s.expected, *s.out)) return fallback;
    }
    if (!c.contains("target")) return refuse("camera/target", "missing");
    const Json& t = c["target"];
    if (!t.is_array() || t.size() != 3) return refuse("camera/target", shown(t) + " refused (expected [x, y, z])");
    for (size_t i = 0; i < 3; ++i)
        if (!number("target/" + std::to_string(i), t[i], -kMaxCameraTarget, kMaxCameraTarget, false,
                    "a finite number of -10000 to 10000", cam.target[static_cast<int>(i)]))
            return fallback;
    return cam;
}
}  // namespace

std::string session_to_json(const SessionState& s) {
    Json j;
    j["format"] = "furlab-session";
    j["written_at"] = s.written_at != 0 ? s.written_at : static_cast<double>(std::time(nullptr));
    j["preset_name"] = s.preset_name;
    j["preset_path"] = s.preset_path;
    j["export_folder"] = s.export_folder;
    j["camera"] = {{"target", {s.camera.target.x, s.camera.target.y, s.camera.target.z}},
                   {"yaw", s.camera.yaw},
                   {"pitch", s.camera.pitch},
                   {"distance", s.camera.distance}};
    j["look"] = look_json(s.preset_name, s.look);
    j["saved"] = look_json(s.preset_name, s.saved);
    return j.dump(2) + "\n";
}

std::optional<SessionState> session_from_json(const std::string& text, std::string& error,
                                              std::vector<std::string>& warnings) {
    const Json j = Json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.value("format", "") != "furlab-session") {
        error = "not a furlab session file";
        return std::nullopt;
    }
    try {
        SessionState s;
        s.written_at = j.value("written_at", 0.0);
        s.preset_name = j.value("preset_name", "untitled");
        s.preset_path = j.value("preset_path", "");
        s.export_folder = j.value("export_folder", "");
        // Warnings only once the file is taken: a file refused whole says one thing.
        std::vector<std::string> camera_warnings;
        s.camera = read_camera(j, camera_warnings);
        for (auto [key, into] : {std::pair{"look", &s.look}, std::pair{"saved", &s.saved}}) {
            PresetLoad l = parse_preset(j.at(key).dump());
            if (!l.ok) {
                error = std::string("its ") + key + ": " + (l.errors.empty() ? "not a preset" : l.errors.front());
                return std::nullopt;
            }
            *into = l.preset.params;
        }
        warnings.insert(warnings.end(), camera_warnings.begin(), camera_warnings.end());
        return s;
    } catch (const nlohmann::json::exception& e) {
        error = std::string("a value is missing or of the wrong type (") + e.what() + ")";
        return std::nullopt;
    }
}

bool save_session_file(const std::filesystem::path& file, const SessionState& state, std::string& error) {
    return write_file_atomically(file.string(), session_to_json(state), error);
}

std::optional<SessionState> load_session_file(const std::filesystem::path& file, std::string& error,
                                              std::vector<std::string>& warnings) {
    error.clear();
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return std::nullopt;
    std::optional<std::string> text = read_text(file, kMaxSessionBytes, error);
    if (!text) return std::nullopt;
    std::vector<std::string> found;
    std::optional<SessionState> s = session_from_json(*text, error, found);
    if (!s) error = printable(file.string()) + ": " + error;
    for (const std::string& w : found) warnings.push_back(printable(file.string()) + ": " + w);
    return s;
}

std::string recent_models_to_json(const std::vector<std::string>& paths) {
    Json j;
    j["format"] = "furlab-recent-models";
    // As many as are read back: a longer list would only be cut on the next start.
    j["models"] = std::vector<std::string>(paths.begin(), paths.begin() + static_cast<std::ptrdiff_t>(std::min(
                                                                             paths.size(), kMaxRecentModelFiles)));
    return j.dump(2) + "\n";
}

std::vector<std::string> recent_models_from_json(const std::string& text, std::string& error,
                                                 std::vector<std::string>& warnings) {
    const Json j = Json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.value("format", "") != "furlab-recent-models" ||
        !j.contains("models") || !j["models"].is_array()) {
        error = "not a furlab list of recent models";
        return {};
    }
    std::vector<std::string> out;
    size_t not_paths = 0, past = 0;
    for (const Json& m : j["models"]) {
        if (!m.is_string() || m.get<std::string>().empty()) ++not_paths;
        else if (out.size() == kMaxRecentModelFiles) ++past;
        else out.push_back(m.get<std::string>());
    }
    if (not_paths > 0)
        warnings.push_back("models: " + std::to_string(not_paths) + " entries that are not paths left out");
    if (past > 0)
        warnings.push_back("models: " + std::to_string(past) + " entries past the first " +
                           std::to_string(kMaxRecentModelFiles) + " left out");
    return out;
}

bool save_recent_models(const std::filesystem::path& file, const std::vector<std::string>& paths, std::string& error) {
    return write_file_atomically(file.string(), recent_models_to_json(paths), error);
}

std::vector<std::string> load_recent_models(const std::filesystem::path& file, std::string& error,
                                            std::vector<std::string>& warnings) {
    error.clear();
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return {};
    std::optional<std::string> text = read_text(file, kMaxConfigBytes, error);
    if (!text) return {};
    std::vector<std::string> found;
    std::vector<std::string> out = recent_models_from_json(*text, error, found);
    if (!error.empty()) error = printable(file.string()) + ": " + error;
    for (const std::string& w : found) warnings.push_back(printable(file.string()) + ": " + w);
    return out;
}

Autosaver::Step Autosaver::step(double now, const Look& look, const Look& saved, uint64_t painted) {
    const uint64_t l = look_.observe(look), s = saved_.observe(saved);
    if (painted == 0 && as_saved_.get(l, s, [&] { return equal_as_saved(look, saved); }))
        return written_ ? remove : nothing;
    if (now - last_ < period_) return nothing;
    if (written_ && painted == written_painted_ && as_written_.get(l, written_look_.observe(last_look_),
                                    [&] { return equal_as_saved(look, last_look_); }))
        return nothing;
    return write;
}

void Autosaver::done(Step step, double now, const Look& look, uint64_t painted) {
    if (step == write) {
        written_ = true;
        written_painted_ = painted;
        last_ = now;
        last_look_ = look;
    } else if (step == remove) {
        written_ = false;
    }
}

}  // namespace furlab
