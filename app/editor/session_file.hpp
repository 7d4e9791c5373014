// session_file.hpp: nothing lost between sessions. The editor's state (the look on
// screen, what its preset file holds, the preset's name and file, the camera) as a
// small JSON file in the config folder: session.json, written on a clean exit and
// read on the next start; and autosave.json, written every few seconds while an
// unsaved look changes and removed on a clean exit, so that its presence at start
// means furlab was killed or crashed, and the look can be offered back. Writes go
// through io/atomic_file.hpp (a crash mid-write never leaves half a file); a file that
// cannot be used is an error message, never a crash, and a value in it that could not
// be used (a camera at distance 0 or NaN, a list of 10,000 models) is refused when
// read, with a warning the editor shows. The look is stored as preset JSON
// (presets/preset.hpp), so old files migrate like presets. No GLFW, no ImGui.
#pragma once

#include "params/fur_params.hpp"
#include "params/look_revision.hpp"
#include "renderer/camera.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace furlab {

struct SessionState {
    Look look;   // what was on screen
    Look saved;  // what the look's preset holds (the unsaved marker compares with it)
    std::string preset_name = "untitled";
    std::string preset_path;  // the artist's preset file; empty for none or a library one
    Camera camera;            // target, yaw, pitch and distance are kept
    double written_at = 0;    // seconds since the epoch, for "from 14:02"
    std::string export_folder;  // where the last export went: the export dialog's next default
};

constexpr std::size_t kMaxSessionBytes = 1024 * 1024;

// The camera values a session may bring back. Far wider than the editor's own limits
// (the wheel's 0.3..50, the drag's pitch of +-1.5) and any framing, so only a broken
// or hand-made file is refused: distance 0 or below, or 1e300 (inf as a float), would
// put the eye inside the target or at infinity; a pitch of +-pi/2 or more turns the
// view upside down; a yaw or target component beyond +-1e4 has lost its precision as a
// float (and the model) long before.
constexpr double kMinCameraDistance = 1e-3, kMaxCameraDistance = 1e4;
constexpr double kMaxCameraPitch = 1.5707963267948966;  // exclusive
constexpr double kMaxCameraYaw = 1e4, kMaxCameraTarget = 1e4;

std::string session_to_json(const SessionState& state);
// The state in `text`; nullopt with the reason in `error` when it is not one. A camera
// value that is missing, not a number or out of range gives the default camera, and a
// line in `warnings` naming the key and the value ("camera/distance: 0 refused (expected
// ...); the default camera is used").
std::optional<SessionState> session_from_json(const std::string& text, std::string& error,
                                              std::vector<std::string>& warnings);

bool save_session_file(const std::filesystem::path& file, const SessionState& state, std::string& error);
// nullopt with an empty `error` when `file` does not exist, else with the reason.
// `warnings` as session_from_json's, each prefixed with the file.
std::optional<SessionState> load_session_file(const std::filesystem::path& file, std::string& error,
                                              std::vector<std::string>& warnings);

// The models last opened in the editor (most recent first), kept as recent_models.json
// in the config folder beside the session: written (atomically) as soon as a model
// loads, so that a crash does not lose it. A missing file is an empty list; one that
// is not a list of paths is an empty list with the reason in `error`. At most
// kMaxRecentModelFiles paths are written and read (the browser shows fewer,
// kRecentModels): entries past them, and ones that are not paths, are left out with a
// line in `warnings`.
constexpr std::size_t kMaxRecentModelFiles = 20;
std::string recent_models_to_json(const std::vector<std::string>& paths);
std::vector<std::string> recent_models_from_json(const std::string& text, std::string& error,
                                                 std::vector<std::string>& warnings);
bool save_recent_models(const std::filesystem::path& file, const std::vector<std::string>& paths, std::string& error);
std::vector<std::string> load_recent_models(const std::filesystem::path& file, std::string& error,
                                            std::vector<std::string>& warnings);

// When to write the autosave: at most every `period` seconds, only while the look
// differs from its preset, and only when it changed since the last autosave. Once the
// look is saved (or put back as it was) the autosave is to be removed.
class Autosaver {
public:
    enum Step { nothing, write, remove };
    explicit Autosaver(double period) : period_(period) {}
    // What to do at `now` (seconds, any clock) for this look. `painted`: the revision
    // of unsaved groom strokes (0: none), which are unsaved changes too.
    Step step(double now, const Look& look, const Look& saved, uint64_t painted = 0);
    // After the write (or the removal) was done.
    void done(Step step, double now, const Look& look, uint64_t painted = 0);

private:
    double period_, last_ = -1e300;
    bool written_ = false;  // an autosave file is there (ours)
    uint64_t written_painted_ = 0;
    Look last_look_;
    // The comparisons as saved, kept until a look's revision changes (look_revision.hpp).
    LookRevision look_, saved_, written_look_;
    KeptComparison as_saved_, as_written_;
};

}  // namespace furlab
