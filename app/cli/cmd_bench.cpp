// cmd_bench.cpp: `furlab bench`: frame times of the real renderer, headless. Each
// frame ends with glFinish so the time is the GPU's (or llvmpipe's) whole work, not
// just the submission.
#include "app/cli/commands.hpp"
#include "app/cli/bench_report.hpp"
#include "app/cli/headless.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace furlab::cli {

namespace {
const char* kHelp =
    "usage: furlab bench [--model sphere|teapot|FILE] [--size WxH] [--frames N] [--preset FILE] [--set key=value ...]\n"
    "                    [--shaders DIR] [--reload | --sweep KEY=V1,V2,...] [--json]\n"
    "Renders N frames headless (after a warm-up), each ended with glFinish, and prints\n"
    "the median and 95th-percentile frame time and the fps.\n"
    "  --frames N   frames to time (default 30; with --reload, reloads, default 10)\n"
    "  --reload     time hot reloads instead: a rename-save of lighting.glsl in a copy of\n"
    "               the shader folder to the first frame drawn with it, split into parts\n"
    "  --sweep KEY=V1,V2,...  time each value of one setting, in interleaved rounds, and\n"
    "               print a table: KEY is size (values WxH) or a parameter, e.g.\n"
    "               --sweep shells=8,16,32,64,128,256 or --sweep size=320x240,640x480\n"
    "  --json       print exactly one JSON object instead of text\n";


}  // namespace

int cmd_bench(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    Options opts;
    opts.frames = 0;  // not given: 30 frames, or 10 reloads (--frames takes 1..100000)
    // --sweep is this command's own option; the shared parser knows the rest.
    std::string sweep;
    std::vector<std::string> rest;
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--sweep" && i + 1 < args.size()) sweep = args[++i];
        else if (args[i].rfind("--sweep=", 0) == 0) sweep = args[i].substr(8);
        else if (args[i] == "--sweep") {
            err << "furlab bench: --sweep needs KEY=V1,V2,...\n";
            return kUsage;
        } else rest.push_back(args[i]);
    }
    int rc = parse_options(rest, {"--model", "--size", "--frames", "--set", "--preset", "--shaders", "--reload", "--json"},
                           "bench", opts, err);
    if (rc != kOk) return rc;
    if (opts.help) {
        out << kHelp;
        return kOk;
    }
    if (opts.frames == 0) opts.frames = opts.reload ? 10 : 30;
    if (opts.reload && !sweep.empty()) {
        err << "furlab bench: --reload and --sweep time different things; give one\n";
        return kUsage;
    }
    if (opts.reload) return cmd_bench_reload(opts, out, err);
    if (!sweep.empty()) return cmd_bench_sweep(sweep, opts, out, err);
    Headless h;
    if ((rc = open_headless(opts, "bench", h, err)) != kOk) return rc;
    const float aspect = static_cast<float>(opts.width) / static_cast<float>(opts.height);
    Camera camera = h.renderer->default_camera(opts.params, aspect);

    // Warm-up: shader compilation in the driver, buffer uploads, caches.
    for (int i = 0; i < 3; ++i) {
        h.renderer->draw(opts.params, camera, 0.0, h.target);
        glFinish();
    }
    std::vector<double> ms;
    for (int i = 0; i < opts.frames; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        h.renderer->draw(opts.params, camera, i / 60.0, h.target);
        glFinish();
        auto t1 = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    const double median = percentile(ms, 0.5), p95 = percentile(ms, 0.95);
    const std::string gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    char buf[8192];  // room for a model file's path (PATH_MAX is 4096)
    if (opts.json) {
        std::snprintf(buf, sizeof buf,
                      "{\"fps_median\": %.3f, \"frame_ms_median\": %.3f, \"frame_ms_p95\": %.3f, "
                      "\"gl_renderer\": \"%s\", \"width\": %d, \"height\": %d, \"shells\": %d, "
                      "\"model\": \"%s\", \"frames\": %d}\n",
                      1000.0 / median, median, p95, json_escape(gl_renderer).c_str(), opts.width, opts.height,
                      opts.params.shells, json_escape(format_value(*find_field("model"), opts.params)).c_str(), opts.frames);
    } else {
        std::snprintf(buf, sizeof buf,
                      "%s, %dx%d, %s, %d shells, %d frames\n"
                      "frame time: median %.2f ms, p95 %.2f ms\nfps: %.3f (median)\n",
                      gl_renderer.c_str(), opts.width, opts.height,
                      format_value(*find_field("model"), opts.params).c_str(), opts.params.shells, opts.frames,
                      median, p95, 1000.0 / median);
    }
    out << buf;
    return kOk;
}

}  // namespace furlab::cli
