// frame_export.cpp: checking the pattern, the frame loop, progress and Ctrl+C (see
// header).
#include "app/cli/frame_export.hpp"

#include "io/atomic_file.hpp"
#include "assets/image_io.hpp"
#include "renderer/webp_animation.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cctype>
#include <cmath>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace furlab::cli {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;  // a signal handler can only set a flag

void on_interrupt(int) { g_interrupted = 1; }

// Restores the previous SIGINT and SIGTERM handlers on every way out.
struct InterruptGuard {
    struct sigaction old_int {}, old_term {};
    InterruptGuard() {
        g_interrupted = 0;
        struct sigaction sa {};
        sa.sa_handler = on_interrupt;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &old_int);
        sigaction(SIGTERM, &sa, &old_term);
    }
    ~InterruptGuard() {
        sigaction(SIGINT, &old_int, nullptr);
        sigaction(SIGTERM, &old_term, nullptr);
    }
};

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

glm::mat4 turntable_pose(const ExportSettings& s, int i) {
    // i / N of the turn: the frame after the last would be frame 0 again.
    const float angle = s.turntable ? static_cast<float>(glm::radians(s.degrees * i / s.frames)) : 0.0f;
    return glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0.0f, 1.0f, 0.0f));
}

void advance_dynamics(FurDynamics& dynamics, const Look& p, const glm::mat4& model, double fps) {
    dynamics.advance(model, 1.0 / fps, p.motion.stiffness, p.motion.damping);
}

std::optional<ExportKind> check_export(const ExportSettings& s, std::string& error) {
    namespace fs = std::filesystem;
    if (s.frames < 1 || s.frames > kMaxExportFrames) {
        error = "--frames " + std::to_string(s.frames) + ": expected 1 to " + std::to_string(kMaxExportFrames);
        return std::nullopt;
    }
    if (!(s.fps > 0.0 && s.fps <= 240.0)) {
        error = "--fps: expected more than 0 and at most 240";
        return std::nullopt;
    }
    const fs::path path(s.out);
    const std::string name = path.filename().string();
    // Count the conversions: only "%d" with flags and a width ("%03d"), and "%%".
    int conversions = 0;
    for (size_t i = 0; i < s.out.size(); ++i) {
        if (s.out[i] != '%') continue;
        if (i + 1 < s.out.size() && s.out[i + 1] == '%') {
            ++i;
            continue;
        }
        size_t j = i + 1;
        while (j < s.out.size() && (s.out[j] == '0' || s.out[j] == '-')) ++j;
        size_t digits = 0;
        while (j < s.out.size() && std::isdigit(static_cast<unsigned char>(s.out[j])) && digits < 2) ++j, ++digits;
        if (j >= s.out.size() || s.out[j] != 'd') {
            error = "--out " + s.out + ": only %d (with a width, as in %03d) and %% may follow a %";
            return std::nullopt;
        }
        ++conversions;
        i = j;
    }
    const bool webp = ends_with(s.out, ".webp");
    if (webp && conversions > 0) {
        error = "--out " + s.out + ": a .webp holds every frame; it takes no %d";
        return std::nullopt;
    }
    if (!webp && conversions != 1) {
        error = "--out " + s.out + (conversions == 0 ? ": needs a %d for the frame number (out/frame-%03d.png) "
                                                       "or a name ending in .webp"
                                                     : ": has more than one %d");
        return std::nullopt;
    }
    if (!webp && name.find('%') == std::string::npos) {
        error = "--out " + s.out + ": the %d goes in the file name, not the folder";
        return std::nullopt;
    }
    const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        error = "--out " + s.out + ": the folder " + dir.string() + " does not exist";
        return std::nullopt;
    }
    // The files themselves, before the first frame: a FIFO or a device as the target
    // was refused only after every frame had been drawn.
    if (!check_write_target(webp ? s.out : frame_file(s.out, 0), error)) return std::nullopt;
    if (!webp && !check_write_target(frame_file(s.out, s.frames - 1), error)) return std::nullopt;
    return webp ? ExportKind::webp : ExportKind::png_sequence;
}

std::string frame_file(const std::string& pattern, int index) {
    // The pattern is checked: one %d with at most a two-digit width, and %%. Its
    // length is asked first: "%99d" is longer than any fixed margin.
    const int n = std::snprintf(nullptr, 0, pattern.c_str(), index);
    if (n <= 0) return {};
    std::string out(static_cast<size_t>(n) + 1, '\0');
    std::snprintf(out.data(), out.size(), pattern.c_str(), index);
    out.resize(static_cast<size_t>(n));
    return out;
}

std::string progress_text(int done, int total, double elapsed_s) {
    char buf[96];
    if (done <= 0) {
        std::snprintf(buf, sizeof buf, "frame %d/%d", done, total);
    } else {
        const double left = elapsed_s / done * (total - done);
        std::snprintf(buf, sizeof buf, "frame %d/%d, %.1f s left", done, total, left);
    }
    return buf;
}

FrameExporter::FrameExporter(const ExportSettings& s, ExportKind kind, const Look& params, double time,
                             int width, int height)
    : s_(s), kind_(kind), params_(params), time_(time) {
    if (kind_ == ExportKind::webp) webp_ = std::make_unique<WebPAnimation>(width, height, s_.fps);
    // The fur's lag follows the turn frame by frame, 1/fps apart. A whole number of
    // turns loops, so the spring is first run through one loop without drawing: frame
    // 0 then shows the lag the turn carries and the loop has no jump.
    dynamics_.reset(turntable_pose(s_, 0));
    if (s_.turntable && params_.motion.inertia > 0 && std::fmod(s_.degrees, 360.0) == 0.0 && s_.degrees != 0.0)
        for (int i = 1; i <= s_.frames; ++i) advance_dynamics(dynamics_, params_, turntable_pose(s_, i), s_.fps);
}

FrameExporter::~FrameExporter() = default;

bool FrameExporter::step(Renderer& renderer, const Camera& camera, RenderTarget& target, std::string& error) {
    const int i = done_;
    const glm::mat4 model = turntable_pose(s_, i);
    if (i > 0) advance_dynamics(dynamics_, params_, model, s_.fps);
    renderer.draw(params_, camera, time_ + i / s_.fps, target, model, dynamics_.lag());
    if (renderer.interrupted()) return true;  // a part of a frame: not written, not counted
    const Image img = target.read_pixels();
    if (!(webp_ ? webp_->add(img, error) : write_png(frame_file(s_.out, i), img, error))) return false;
    ++done_;
    return true;
}

bool FrameExporter::finish(std::string& written, std::string& error) {
    if (webp_ && !webp_->finish(s_.out, error)) return false;
    written = webp_ ? s_.out : frame_file(s_.out, 0) + " .. " + frame_file(s_.out, s_.frames - 1);
    return true;
}

int export_frames(Headless& h, const Options& opts, const ExportSettings& s, const Camera& camera,
                  std::ostream& out, std::ostream& err, bool progress_in_place) {
    std::string error;
    const auto kind = check_export(s, error);
    if (!kind) {
        err << "furlab render: " << error << "\n";
        return kBadInput;
    }
    InterruptGuard guard;
    // Looked at between batches of shells too, so a big frame stops within a batch.
    h.renderer->set_stop_check([] { return g_interrupted != 0; });
    struct StopCheckScope {
        Renderer& r;
        ~StopCheckScope() { r.set_stop_check({}); }
    } stop_scope{*h.renderer};
    const auto start = std::chrono::steady_clock::now();
    FrameExporter exporter(s, *kind, opts.params, opts.time, opts.width, opts.height);
    while (!exporter.all_drawn()) {
        if (g_interrupted) break;
        if (!exporter.step(*h.renderer, camera, h.target, error)) {
            if (progress_in_place) err << "\n";
            err << "furlab render: " << error << "\n";
            return kBadInput;
        }
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::string text = progress_text(exporter.done(), s.frames, elapsed);
        if (progress_in_place) err << "\r" << text << "   " << std::flush;
        else err << text << "\n";
    }
    const int written = exporter.done();
    if (progress_in_place) err << "\n";
    if (g_interrupted) {
        // The PNGs written are whole; an unfinished WebP is not written at all.
        err << "furlab render: interrupted after " << written << " of " << s.frames << " frames"
            << (*kind == ExportKind::webp ? "; no .webp written\n" : "; the frames written are complete\n");
        return 130;
    }
    std::string name;
    if (!exporter.finish(name, error)) {
        err << "furlab render: " << error << "\n";
        return kBadInput;
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.2f frames/s", written / (secs > 0 ? secs : 1e-9));
    out << "wrote " << name << " (" << written << " frames, " << opts.width << "x" << opts.height
        << (s.turntable ? ", turning " + std::to_string(static_cast<int>(s.degrees)) + " degrees" : std::string())
        << ", " << rate << ")\n";
    return kOk;
}

}  // namespace furlab::cli
