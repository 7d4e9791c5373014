// bench_sweep.cpp: `furlab bench --sweep KEY=V1,V2,...`: how frame time grows with one
// setting, a row per value. KEY is `size` (values WxH) or any parameter whose values
// have no comma (shells, frequency, pattern, antialias, ...). The values are timed in
// interleaved rounds (every value once per round, in order) so that a machine whose
// speed drifts (llvmpipe sharing two cores) shifts every row alike, and the ratios
// between rows, which are what a sweep is for, hold. Not here: the single-setting
// bench (cmd_bench.cpp).
#include "app/cli/bench_report.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/headless.hpp"
#include "params/coats.hpp"
#include "params/param_parse.hpp"

#include <epoxy/gl.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>

namespace furlab::cli {

namespace {

struct SweepPoint {
    std::string label;
    Look params;
    int width = 0, height = 0;
    RenderTarget target;
    std::vector<double> ms;
};

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string item;
    std::istringstream in(s);
    while (std::getline(in, item, sep)) out.push_back(item);
    return out;
}

// The points of `spec` ("KEY=V1,V2,..."), or nullopt after one line on `err`.
std::optional<std::vector<SweepPoint>> parse_sweep(const std::string& spec, const Options& opts, std::ostream& err) {
    const std::string prefix = "furlab bench: --sweep: ";
    const size_t eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size()) {
        err << prefix << "expected KEY=V1,V2,... (KEY: size or a parameter), got '" << spec << "'\n";
        return std::nullopt;
    }
    const std::string key = spec.substr(0, eq);
    // A setting path: "length" (every coat's), "coats.1.length", "coats.0.visible";
    // apply_assignment below says what is wrong with one that is not.
    int coat = -1;
    std::string why;
    const FieldInfo* field = key == "size" ? nullptr : find_setting(opts.params, key, coat, why);
    if (field && (field->type == FieldType::Color || field->type == FieldType::Vec3)) {
        err << prefix << key << " cannot be swept: its values have commas\n";
        return std::nullopt;
    }
    std::vector<SweepPoint> points;
    for (const std::string& v : split(spec.substr(eq + 1), ',')) {
        SweepPoint p{v, opts.params, opts.width, opts.height, {}, {}};
        if (key == "size") {
            const size_t x = v.find('x');
            bool ok = x != std::string::npos;
            try {
                size_t used = 0;
                if (ok) p.width = std::stoi(v.substr(0, x), &used), ok = used == x;
                if (ok) p.height = std::stoi(v.substr(x + 1), &used), ok = used == v.size() - x - 1;
            } catch (const std::exception&) {
                ok = false;
            }
            if (!ok || p.width < 1 || p.height < 1 || p.width > 8192 || p.height > 8192) {
                err << prefix << "size: expected WIDTHxHEIGHT with each in 1..8192, got '" << v << "'\n";
                return std::nullopt;
            }
        } else if (ParseResult r = apply_assignment(p.params, key + "=" + v); !r.ok) {
            err << prefix << r.error << "\n";
            return std::nullopt;
        }
        points.push_back(std::move(p));
    }
    if (points.size() < 2) {
        err << prefix << "give at least two values to compare, got '" << spec << "'\n";
        return std::nullopt;
    }
    return points;
}

}  // namespace

int cmd_bench_sweep(const std::string& spec, const Options& opts, std::ostream& out, std::ostream& err) {
    // The context first, so that it outlives the points' targets: deleted after it,
    // with the caller's context current again, their names would delete the caller's
    // own objects (the GL tests' shared renderer lost textures so).
    Headless h;
    Options opened = opts;  // with --animation resolved to the model's clip
    if (!parse_sweep(spec, opts, err)) return kBadInput;  // said before the shaders build
    if (int rc = open_headless(opened, "bench", h, err); rc != kOk) return rc;
    std::optional<std::vector<SweepPoint>> points = parse_sweep(spec, opened, err);
    if (!points) return kBadInput;
    for (SweepPoint& p : *points) {
        std::string error;
        if (error = h.assets.prepare(p.params); !error.empty() || !p.target.create(p.width, p.height, error)) {
            err << "furlab bench: " << p.label << ": " << error << "\n";
            return kBadInput;
        }
    }
    auto frame = [&](SweepPoint& p, double time) {
        const Camera camera = h.renderer->default_camera(p.params, static_cast<float>(p.width) / p.height);
        auto t0 = std::chrono::steady_clock::now();
        h.renderer->draw(p.params, camera, time, p.target);
        glFinish();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    };
    for (SweepPoint& p : *points)
        for (int i = 0; i < 2; ++i) frame(p, 0.0);  // warm-up: compile, upload
    constexpr int kRounds = 3;
    const int per_round = std::max(1, opts.frames / kRounds);
    for (int r = 0; r < kRounds; ++r)
        for (SweepPoint& p : *points)
            for (int i = 0; i < per_round; ++i) p.ms.push_back(frame(p, (r * per_round + i) / 60.0));

    const std::string gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string key = spec.substr(0, spec.find('='));
    const double first = percentile(points->front().ms, 0.5);
    char buf[512];
    if (opts.json) {
        out << "{\"sweep\": \"" << json_escape(key) << "\", \"gl_renderer\": \"" << json_escape(gl_renderer)
            << "\", \"frames_each\": " << kRounds * per_round << ", \"rows\": [";
        for (size_t i = 0; i < points->size(); ++i) {
            const SweepPoint& p = (*points)[i];
            const double m = percentile(p.ms, 0.5);
            std::snprintf(buf, sizeof buf,
                          "%s{\"value\": \"%s\", \"width\": %d, \"height\": %d, \"frame_ms_median\": %.3f, "
                          "\"frame_ms_p95\": %.3f, \"fps_median\": %.3f}",
                          i ? ", " : "", json_escape(p.label).c_str(), p.width, p.height, m, percentile(p.ms, 0.95),
                          1000.0 / m);
            out << buf;
        }
        out << "]}\n";
        return kOk;
    }
    out << gl_renderer << ", " << format_value(*find_field("model"), opts.params) << ", method "
        << format_value(*find_field("method"), opts.params) << ", " << kRounds * per_round
        << " frames each in " << kRounds << " interleaved rounds\n"
        << "| " << key << " | frame ms (median) | p95 ms | fps | time vs " << points->front().label << " |\n"
        << "| --- | --- | --- | --- | --- |\n";
    for (const SweepPoint& p : *points) {
        const double m = percentile(p.ms, 0.5);
        std::snprintf(buf, sizeof buf, "| %s | %.2f | %.2f | %.2f | %.2fx |\n", p.label.c_str(), m,
                      percentile(p.ms, 0.95), 1000.0 / m, m / first);
        out << buf;
    }
    return kOk;
}

}  // namespace furlab::cli
