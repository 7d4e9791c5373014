// bench_report.hpp: what `furlab bench` (cmd_bench.cpp) and `furlab bench --reload`
// (cmd_bench_reload.cpp) share: the reload benchmark's entry point, and escaping a
// string (the GL renderer's name) for the one-line JSON both print with --json.
#pragma once

#include "app/cli/cli_args.hpp"

#include <ostream>
#include <string>

namespace furlab::cli {

// `furlab bench --reload` with its options already parsed.
int cmd_bench_reload(const Options& opts, std::ostream& out, std::ostream& err);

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
