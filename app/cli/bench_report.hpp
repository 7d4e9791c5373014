// bench_report.hpp: what `furlab bench` (cmd_bench.cpp), `bench --reload`
// (cmd_bench_reload.cpp) and `bench --sweep` (bench_sweep.cpp) share: their entry
// points, the percentile of frame times, and escaping a string (the GL renderer's
// name) for the one-line JSON each prints with --json.
#pragma once

#include "app/cli/cli_args.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

namespace furlab::cli {

// `furlab bench --reload` with its options already parsed.
int cmd_bench_reload(const Options& opts, std::ostream& out, std::ostream& err);

// `furlab bench --sweep KEY=V1,V2,...` with the other options already parsed.
int cmd_bench_sweep(const std::string& spec, const Options& opts, std::ostream& out, std::ostream& err);

// Nearest-rank percentile: the smallest value with at least q of the samples at or
// below it (`v` not empty).
inline double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

inline std::string json_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        if (static_cast<unsigned char>(c) < 0x20) continue;
        o += c;
    }
    return o;
}

}  // namespace furlab::cli
