// cli_args.hpp: the options the furlab commands share (--model, --size, --time,
// --set, --shaders, --out, --frames, --fps, --turntable, --json, --reload, --view, --target), parsed into one struct. Each command
// names the options it accepts; anything else is a usage error. Values go through
// the field table, so `--set` accepts exactly what presets and the panel accept.
#pragma once

#include "params/fur_params.hpp"

#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace furlab::cli {

// Exit codes of every command.
constexpr int kOk = 0;
constexpr int kBadInput = 1;  // a value, key, file or path that is not what was expected
constexpr int kUsage = 2;     // unknown option, missing argument

struct Options {
    Look params;
    int width = 640;
    int height = 480;
    double time = 0.0;
    std::string shader_dir;
    std::string out;
    int frames = 30;
    bool has_frames = false;  // --frames given (render: export N frames)
    double fps = 24.0;        // --fps: the clip's frame rate (render --frames)
    bool has_fps = false;
    bool turntable = false;   // --turntable DEGREES: the model turns that much over the clip
    double turntable_deg = 360.0;
    bool json = false;
    bool reload = false;  // bench --reload
    bool help = false;
    std::string preset;  // --preset FILE, loaded into params before any --set
    // --animation NAME|INDEX: the model's clip to play (render, bench), resolved to
    // params.scene.animation once the model is read (open_headless).
    std::string animation;
    // The files the preset named (model, maps; resolved), by key: a failure to load one
    // that no --model or --set replaced says whose it is.
    std::map<std::string, std::string> preset_files;
    // --view YAW,PITCH[,DISTANCE] in degrees (and model units): where the camera looks
    // from (render only); without a distance the framing's is kept. --target X,Y,Z:
    // the point it looks at (default: the middle of the model's box). The editor's
    // export says these of its view, so the command line draws the same frames.
    bool has_view = false;
    float view_yaw_deg = 0.0f;
    float view_pitch_deg = 0.0f;
    float view_distance = 0.0f;  // 0: the framing's
    bool has_target = false;
    glm::vec3 view_target{0.0f};
};

// Parses `args` (after the command name). Returns kOk, or kUsage / kBadInput after
// writing one line to `err` that names the option or value and what was expected.
// `--preset FILE` (where allowed) is applied first, whatever its position, so that
// `--set` always refines the preset; its warnings go to `err` too.
// Every option takes "--opt value" and "--opt=value" alike; a flag given a value
// ("--json=1") is a usage error. `--out` naming a directory, or the --preset file, is
// refused (kBadInput) before any work.
int parse_options(const std::vector<std::string>& args, const std::set<std::string>& allowed,
                  const std::string& command, Options& opts, std::ostream& err);

// Whether `a` and `b` name the same file (existing: the same inode; otherwise the same
// resolved path), so that no command writes its output over one of its inputs.
bool same_file(const std::string& a, const std::string& b);

}  // namespace furlab::cli
