// cmd_bench.cpp: `furlab bench`: frame times of the real renderer, headless. Each
// frame ends with glFinish so the time is the GPU's (or llvmpipe's) whole work, not
// just the submission. Each pass of the frame is timed too (GL timer queries,
// renderer/pass_timer.hpp), unless --no-passes: the medians say what a look costs.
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
    "usage: furlab bench [--model sphere|teapot|FILE] [--size WxH] [--frames N] [--preset FILE] [--coats N]\n"
    "                    [--set key=value ...] [--animation NAME|INDEX]\n"
    "                    [--shaders DIR] [--reload | --sweep KEY=V1,V2,...] [--json] [--no-passes]\n"
    "Renders N frames headless (after a warm-up), each ended with glFinish, and prints\n"
    "the median and 95th-percentile frame time and the fps; then, in up to 10 frames of\n"
    "their own, the median time of each pass of the frame (base, shells or march, fins,\n"
    "post), each finished before the next, and what GL timer queries say of them.\n"
    "  --frames N   frames to time (default 30; with --reload, reloads, default 10)\n"
    "  --animation NAME|INDEX  play the model's clip over the frames (at 60 a second);\n"
    "               --sweep animation=-1,0 times the model still against clip 0\n"
    "  --reload     time hot reloads instead: a rename-save of lighting.glsl in a copy of\n"
    "               the shader folder to the first frame drawn with it, split into parts\n"
    "  --sweep KEY=V1,V2,...  time each value of one setting, in interleaved rounds, and\n"
    "               print a table: KEY is size (values WxH) or a parameter, e.g.\n"
    "               --sweep shells=8,16,32,64,128,256 or --sweep size=320x240,640x480\n"
    "  --json       print exactly one JSON object instead of text (the passes as\n"
    "               \"passes\": {\"base\": ms, ...} and the queries' \"passes_gpu\")\n"
    "  --no-passes  leave the passes out\n";


}  // namespace

int cmd_bench(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    Options opts;
    opts.frames = 0;  // not given: 30 frames, or 10 reloads (--frames takes 1..100000)
    // --sweep is this command's own option; the shared parser knows the rest.
    std::string sweep;
    bool passes = true;
    std::vector<std::string> rest;
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--sweep" && i + 1 < args.size()) sweep = args[++i];
        else if (args[i].rfind("--sweep=", 0) == 0) sweep = args[i].substr(8);
        else if (args[i] == "--no-passes") passes = false;
        else if (args[i] == "--sweep") {
            err << "furlab bench: --sweep needs KEY=V1,V2,...\n";
            return kUsage;
        } else rest.push_back(args[i]);
    }
    int rc = parse_options(rest, {"--model", "--size", "--frames", "--set", "--coats", "--preset", "--shaders", "--reload", "--json", "--animation"},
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
    // Then the passes, in frames of their own: a timed frame finishes each pass before
    // the next (renderer/pass_timer.hpp), so it is slower than the frames above.
    struct Samples {
        std::string name;
        std::vector<double> ms, gpu_ms;
    };
    std::vector<Samples> pass_ms;  // in the frame's order
    h.renderer->set_pass_timing(passes);
    for (int i = 0; passes && i < std::min(opts.frames, 10); ++i) {
        h.renderer->draw(opts.params, camera, i / 60.0, h.target);
        for (const PassTime& p : h.renderer->wait_for_pass_times()) {
            auto it = std::find_if(pass_ms.begin(), pass_ms.end(), [&](const Samples& e) { return e.name == p.name; });
            if (it == pass_ms.end()) it = pass_ms.insert(pass_ms.end(), {p.name, {}, {}});
            it->ms.push_back(p.ms);
            it->gpu_ms.push_back(p.gpu_ms);
        }
    }
    h.renderer->set_pass_timing(false);
    const double median = percentile(ms, 0.5), p95 = percentile(ms, 0.95);
    std::string passes_json, gpu_json, passes_text, gpu_text;
    for (const Samples& s : pass_ms) {
        char one[160];
        const char* sep = passes_json.empty() ? "" : ", ";
        const double m = percentile(s.ms, 0.5), g = percentile(s.gpu_ms, 0.5);
        std::snprintf(one, sizeof one, "%s\"%s\": %.3f", sep, s.name.c_str(), m);
        passes_json += one;
        std::snprintf(one, sizeof one, "%s\"%s\": %.3f", sep, s.name.c_str(), g);
        gpu_json += one;
        std::snprintf(one, sizeof one, "%s%s %.2f", sep, s.name.c_str(), m);
        passes_text += one;
        std::snprintf(one, sizeof one, "%s%s %.2f", sep, s.name.c_str(), g);
        gpu_text += one;
    }
    if (passes) {
        passes_text = "passes (median ms, each finished before the next): " + passes_text +
                      "\n  GL timer queries (ms): " + gpu_text + "\n";
    }
    const std::string gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    char buf[8192];  // room for a model file's path (PATH_MAX is 4096)
    if (opts.json) {
        std::snprintf(buf, sizeof buf,
                      "{\"fps_median\": %.3f, \"frame_ms_median\": %.3f, \"frame_ms_p95\": %.3f, "
                      "\"gl_renderer\": \"%s\", \"width\": %d, \"height\": %d, \"shells\": %d, "
                      "\"model\": \"%s\", \"frames\": %d, \"passes\": {%s}, \"passes_gpu\": {%s}}\n",
                      1000.0 / median, median, p95, json_escape(gl_renderer).c_str(), opts.width, opts.height,
                      opts.params.view.shells, json_escape(format_value(*find_field("model"), opts.params)).c_str(), opts.frames,
                      passes_json.c_str(), gpu_json.c_str());
    } else {
        std::snprintf(buf, sizeof buf,
                      "%s, %dx%d, %s, %d shells, %d frames\n"
                      "frame time: median %.2f ms, p95 %.2f ms\nfps: %.3f (median)\n%s",
                      gl_renderer.c_str(), opts.width, opts.height,
                      format_value(*find_field("model"), opts.params).c_str(), opts.params.view.shells, opts.frames,
                      median, p95, 1000.0 / median, passes_text.c_str());
    }
    out << buf;
    return kOk;
}

}  // namespace furlab::cli
