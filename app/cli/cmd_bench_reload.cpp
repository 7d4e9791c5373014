// cmd_bench_reload.cpp: `furlab bench --reload`: the hot-reload latency of the shell
// shaders, split into its parts, on a copy of the shader folder. Each round saves
// lighting.glsl (included by the shells and the fins) the way vim does, a temporary
// renamed over it, with a new comment so that no compiler cache can answer, and times
// from that rename to the end of the first frame drawn with the new programs:
//   picked up  the folder watch reports it (inotify, plus its 5 ms settle)
//   glslang    validation of the variant in use
//   GL build   compile and link of the variant in use
//   frame      the first frame with the new programs (llvmpipe compiles its code for
//              the new shaders during this draw), against a frame without a reload.
#include "app/cli/bench_report.hpp"
#include "app/cli/headless.hpp"
#include "live/shader_reload.hpp"
#include "live/shader_watch.hpp"
#include "renderer/shader_files.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include <unistd.h>

namespace furlab::cli {

namespace fs = std::filesystem;

namespace {

double seconds_now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int cmd_bench_reload(const Options& given, std::ostream& out, std::ostream& err) {
    Options opts = given;
    std::string error;
    auto source = find_shader_dir(opts.shader_dir, error);
    if (!source) {
        err << "furlab bench: " << error << "\n";
        return kBadInput;
    }
    const fs::path dir = fs::temp_directory_path() / ("furlab-reload-bench-" + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::copy(*source, dir, fs::copy_options::recursive, ec);
    if (ec) {
        err << "furlab bench: cannot copy " << source->string() << " to " << dir.string() << ": " << ec.message() << "\n";
        return kBadInput;
    }
    struct Cleanup {
        fs::path dir;
        ~Cleanup() {
            std::error_code e;
            fs::remove_all(dir, e);
        }
    } cleanup{dir};
    opts.shader_dir = dir.string();
    Headless h;
    int rc = open_headless(opts, "bench", h, err);
    if (rc != kOk) return rc;
    const float aspect = static_cast<float>(opts.width) / static_cast<float>(opts.height);
    Camera camera = h.renderer->default_camera(opts.params, aspect);
    for (int i = 0; i < 3; ++i) {
        h.renderer->draw(opts.params, camera, 0.0, h.target);
        glFinish();
    }
    auto original = read_text_file(dir / "lighting.glsl", error);
    if (!original) {
        err << "furlab bench: " << error << "\n";
        return kBadInput;
    }
    ShaderWatch watch(dir);
    std::vector<double> picked, glslang, build, frame, plain, total;
    for (int round = 0; round < opts.frames; ++round) {
        const fs::path tmp = dir / "lighting.glsl.bench-tmp";
        std::ofstream(tmp) << *original << "// bench edit " << round << " " << ::getpid() << "\n";
        fs::rename(tmp, dir / "lighting.glsl");
        const double t_event = seconds_now();
        double t_picked = t_event;
        for (bool seen = false; !seen;) {
            t_picked = seconds_now();
            seen = !watch.poll(t_picked).empty();
            if (t_picked - t_event > 5.0) {
                err << "furlab bench: the folder watch did not report the save within 5 s\n";
                return kBadInput;
            }
            if (!seen) std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        t_picked = seconds_now();
        ReloadResult r = reload_shader_dir(*h.renderer, opts.params, dir);
        if (!r.ok) {
            for (const std::string& e : r.errors) err << e << "\n";
            return kBadInput;
        }
        const double t_built = seconds_now();
        h.renderer->draw(opts.params, camera, round / 60.0, h.target);
        glFinish();
        const double t_frame = seconds_now();
        h.renderer->draw(opts.params, camera, round / 60.0, h.target);
        glFinish();
        const double t_plain = seconds_now();
        picked.push_back((t_picked - t_event) * 1000.0);
        glslang.push_back(r.validate_ms);
        build.push_back(r.build_ms);
        frame.push_back((t_frame - t_built) * 1000.0);
        plain.push_back((t_plain - t_frame) * 1000.0);
        total.push_back((t_frame - t_event) * 1000.0);
    }
    const std::string gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    char buf[1024];
    if (opts.json) {
        std::snprintf(buf, sizeof buf,
                      "{\"reload_ms_median\": %.3f, \"picked_up_ms\": %.3f, \"glslang_ms\": %.3f, "
                      "\"gl_build_ms\": %.3f, \"first_frame_ms\": %.3f, \"plain_frame_ms\": %.3f, "
                      "\"rounds\": %d, \"width\": %d, \"height\": %d, \"gl_renderer\": \"%s\"}\n",
                      median(total), median(picked), median(glslang), median(build), median(frame), median(plain),
                      opts.frames, opts.width, opts.height, json_escape(gl_renderer).c_str());
    } else {
        std::snprintf(buf, sizeof buf,
                      "%s, %dx%d, %d reloads of lighting.glsl (rename-saves), medians:\n"
                      "save to first frame: %.1f ms = picked up %.1f + glslang %.1f + GL build %.1f + "
                      "first frame %.1f (a frame without a reload: %.1f)\n",
                      gl_renderer.c_str(), opts.width, opts.height, opts.frames, median(total), median(picked),
                      median(glslang), median(build), median(frame), median(plain));
    }
    out << buf;
    return kOk;
}

}  // namespace furlab::cli
