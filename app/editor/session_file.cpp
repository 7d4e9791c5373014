// session_file.cpp: session.json and autosave.json (see header).
#include "app/editor/session_file.hpp"

#include "io/atomic_file.hpp"
#include "io/file_read.hpp"
#include "presets/preset.hpp"

#include <nlohmann/json.hpp>

#include <ctime>

namespace furlab {

namespace {
using Json = nlohmann::ordered_json;

Json look_json(const std::string& name, const FurParams& p) { return Json::parse(preset_to_json(Preset{name, "", p})); }
}  // namespace

std::string session_to_json(const SessionState& s) {
    Json j;
    j["format"] = "furlab-session";
    j["written_at"] = s.written_at != 0 ? s.written_at : static_cast<double>(std::time(nullptr));
    j["preset_name"] = s.preset_name;
    j["preset_path"] = s.preset_path;
    j["camera"] = {{"target", {s.camera.target.x, s.camera.target.y, s.camera.target.z}},
                   {"yaw", s.camera.yaw},
                   {"pitch", s.camera.pitch},
                   {"distance", s.camera.distance}};
    j["look"] = look_json(s.preset_name, s.look);
    j["saved"] = look_json(s.preset_name, s.saved);
    return j.dump(2) + "\n";
}

std::optional<SessionState> session_from_json(const std::string& text, std::string& error) {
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
        const Json& c = j.at("camera");
        const Json& t = c.at("target");
        s.camera.target = glm::vec3(t.at(0).get<float>(), t.at(1).get<float>(), t.at(2).get<float>());
        s.camera.yaw = c.at("yaw").get<float>();
        s.camera.pitch = c.at("pitch").get<float>();
        s.camera.distance = c.at("distance").get<float>();
        for (auto [key, into] : {std::pair{"look", &s.look}, std::pair{"saved", &s.saved}}) {
            PresetLoad l = parse_preset(j.at(key).dump());
            if (!l.ok) {
                error = std::string("its ") + key + ": " + (l.errors.empty() ? "not a preset" : l.errors.front());
                return std::nullopt;
            }
            *into = l.preset.params;
        }
        return s;
    } catch (const nlohmann::json::exception& e) {
        error = std::string("a value is missing or of the wrong type (") + e.what() + ")";
        return std::nullopt;
    }
}

bool save_session_file(const std::filesystem::path& file, const SessionState& state, std::string& error) {
    return write_file_atomically(file.string(), session_to_json(state), error);
}

std::optional<SessionState> load_session_file(const std::filesystem::path& file, std::string& error) {
    error.clear();
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return std::nullopt;
    std::optional<std::string> text = read_text(file, kMaxSessionBytes, error);
    if (!text) return std::nullopt;
    std::optional<SessionState> s = session_from_json(*text, error);
    if (!s) error = file.string() + ": " + error;
    return s;
}

std::string recent_models_to_json(const std::vector<std::string>& paths) {
    Json j;
    j["format"] = "furlab-recent-models";
    j["models"] = paths;
    return j.dump(2) + "\n";
}

std::vector<std::string> recent_models_from_json(const std::string& text, std::string& error) {
    const Json j = Json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.value("format", "") != "furlab-recent-models" ||
        !j.contains("models") || !j["models"].is_array()) {
        error = "not a furlab list of recent models";
        return {};
    }
    std::vector<std::string> out;
    for (const Json& m : j["models"])
        if (m.is_string() && !m.get<std::string>().empty()) out.push_back(m.get<std::string>());
    return out;
}

bool save_recent_models(const std::filesystem::path& file, const std::vector<std::string>& paths, std::string& error) {
    return write_file_atomically(file.string(), recent_models_to_json(paths), error);
}

std::vector<std::string> load_recent_models(const std::filesystem::path& file, std::string& error) {
    error.clear();
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return {};
    std::optional<std::string> text = read_text(file, kMaxConfigBytes, error);
    if (!text) return {};
    std::vector<std::string> out = recent_models_from_json(*text, error);
    if (!error.empty()) error = file.string() + ": " + error;
    return out;
}

Autosaver::Step Autosaver::step(double now, const FurParams& look, const FurParams& saved) {
    if (equal_as_saved(look, saved)) return written_ ? remove : nothing;
    if (now - last_ < period_) return nothing;
    if (written_ && equal_as_saved(look, last_look_)) return nothing;
    return write;
}

void Autosaver::done(Step step, double now, const FurParams& look) {
    if (step == write) {
        written_ = true;
        last_ = now;
        last_look_ = look;
    } else if (step == remove) {
        written_ = false;
    }
}

}  // namespace furlab
