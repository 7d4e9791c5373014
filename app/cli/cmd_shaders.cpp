// cmd_shaders.cpp: `furlab shaders check [DIR]`: validates every shader program of
// the folder with glslang (no GL needed, so it runs in CI and on any machine), for
// each feature variant the renderer compiles, and prints the diagnostics as
// file:line: message against the files the artist edits. Exit 0 clean, 1 otherwise.
#include "app/cli/cli_args.hpp"
#include "app/cli/commands.hpp"
#include "live/shader_validate.hpp"
#include "renderer/shader_files.hpp"

namespace furlab::cli {

namespace {

const char* kHelp =
    "usage: furlab shaders check [DIR]\n"
    "Validates every shader program in DIR (default: the shader folder furlab uses) with\n"
    "glslang, for every feature variant, and prints file:line: message for each problem.\n"
    "Exit 0 when all compile, 1 otherwise.\n";

}  // namespace

int cmd_shaders(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] != "check" || args.size() > 2) {
        (args.empty() || args[0] != "--help" ? err : out) << kHelp;
        return args.size() == 1 && args[0] == "--help" ? kOk : kUsage;
    }
    if (args.size() == 2 && args[1].rfind("-", 0) == 0) {
        // An option where DIR goes: help, or a usage error, never a folder named "--json".
        const bool help = args[1] == "--help" || args[1] == "-h";
        (help ? out : err) << (help ? "" : "furlab shaders: unknown option '" + args[1] + "'\n") << kHelp;
        return help ? kOk : kUsage;
    }
    std::string error;
    auto dir = find_shader_dir(args.size() == 2 ? args[1] : "", error);
    if (!dir) {
        err << "furlab shaders: " << error << "\n";
        return kBadInput;
    }
    std::vector<ShaderDiagnostic> diagnostics;
    const bool all_ok = validate_shader_dir(*dir, all_variant_defines(), diagnostics);
    for (const ShaderDiagnostic& d : diagnostics) out << d.to_string() << "\n";
    if (all_ok) out << dir->string() << ": all shaders compile\n";
    return all_ok ? kOk : kBadInput;
}

}  // namespace furlab::cli
