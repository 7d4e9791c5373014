// frame_export.hpp: `furlab render --frames N`: a turntable or a clip to files. The
// frames follow time (wind, animation) at --fps, and with --turntable D the model
// also turns by D degrees over the N frames, so that a full turn loops (the frame
// after the last would be the first). The output is a printf-style pattern with one
// %d (one PNG a frame) or a name ending in .webp (one animated WebP, looping
// forever). Progress goes to stderr: one line updated in place on a terminal, plain
// lines otherwise. Ctrl+C stops within a batch of shells (renderer's stop check), or
// after the file being written, so only complete files are left: every PNG and the WebP go through the atomic writer, and the WebP
// is only written at the end. With inertia the fur lags behind the turn
// (geometry/fur_dynamics.hpp), stepped 1/fps a frame. FrameExporter is the one frame
// loop: the command runs it to the end, the editor's "Export turntable..." a frame or
// a few per UI frame, so both give the same frames and files. Not the renderer
// (renderer/) nor the option parsing.
#pragma once

#include "app/cli/headless.hpp"
#include "geometry/fur_dynamics.hpp"

#include <glm/mat4x4.hpp>

#include <memory>
#include <optional>
#include <ostream>
#include <string>

namespace furlab {
class WebPAnimation;
}

namespace furlab::cli {

enum class ExportKind { png_sequence, webp };

struct ExportSettings {
    int frames = 1;
    double fps = 24.0;
    bool turntable = false;
    double degrees = 360.0;  // over the whole clip, with turntable
    std::string out;         // the pattern
};

inline constexpr int kMaxExportFrames = 100000;

// What `s.out` asks for, or nullopt with `error`: a pattern with no %d that is not
// .webp, more than one conversion, a %d in the folder part, a folder that does not
// exist, a frame count or fps out of range.
std::optional<ExportKind> check_export(const ExportSettings& s, std::string& error);

// The file of frame `index` of a PNG pattern checked by check_export.
std::string frame_file(const std::string& pattern, int index);

// "frame 12/24, 3.1 s left" (the estimate from the mean time of the frames so far).
std::string progress_text(int done, int total, double elapsed_s);

// The model's pose in frame `i` (a turn about +y with turntable, else none).
glm::mat4 turntable_pose(const ExportSettings& s, int i);
// Moves `dynamics` on by one frame (1/fps) to the pose `model`, with p's spring.
void advance_dynamics(FurDynamics& dynamics, const Look& p, const glm::mat4& model, double fps);

// One export under way: frame by frame into the caller's target (its size is the
// clip's), each written as it is drawn (a PNG) or added to the WebP, which finish()
// writes. The look, time and settings are copied at the start, so an edit made while
// it runs does not reach it; the model's pose is the turntable's alone.
class FrameExporter {
public:
    // `s` checked by check_export (`kind` its answer); time is the clip's frame 0.
    FrameExporter(const ExportSettings& s, ExportKind kind, const Look& params, double time, int width,
                  int height);
    ~FrameExporter();
    // Draws frame done() into `target` with `camera` and writes it; false with `error`.
    bool step(Renderer& renderer, const Camera& camera, RenderTarget& target, std::string& error);
    int done() const { return done_; }
    int total() const { return s_.frames; }
    bool all_drawn() const { return done_ >= s_.frames; }
    // After the last frame: writes the WebP (the PNGs are written already). The name
    // of what was written ("turn.webp", "f-000.png .. f-023.png") in `written`.
    bool finish(std::string& written, std::string& error);

private:
    ExportSettings s_;
    ExportKind kind_;
    Look params_;
    double time_;
    FurDynamics dynamics_;
    std::unique_ptr<WebPAnimation> webp_;
    int done_ = 0;
};

// Renders and writes the frames; kOk, kBadInput on a failed write, or 130 when Ctrl+C
// stopped it (after the file being written was complete).
int export_frames(Headless& h, const Options& opts, const ExportSettings& s, const Camera& camera,
                  std::ostream& out, std::ostream& err, bool progress_in_place);

}  // namespace furlab::cli
