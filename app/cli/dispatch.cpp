// dispatch.cpp: picks the sub-command and prints the top-level help.
#include "app/cli/cli_args.hpp"
#include "app/cli/commands.hpp"
#include "app/editor/editor.hpp"

namespace furlab::cli {

namespace {
const char* kUsageText =
    "usage: furlab [editor options]       open the editor ('furlab --help-editor')\n"
    "       furlab <command> [options]\n"
    "commands:\n"
    "  render   render one frame headless to a PNG file\n"
    "  bench    time frames of the renderer headless\n"
    "  params   list every fur parameter (key, type, range, default)\n"
    "  preset   check presets, render their thumbnails\n"
    "  shaders  check the shader files with glslang\n"
    "  model    say how a mesh's UV seams show in the fur\n"
    "  groom    apply grooming strokes (comb, length, ...) to a look's maps\n"
    "'furlab <command> --help' describes each command's options.\n";
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    // Before the editor's options, which it would be taken for.
    if (!args.empty() && args[0] == "--help-editor") return cmd_editor({"--help"}, out, err);
    // No command, or options only: the editor.
    if (args.empty() || (args[0].rfind("--", 0) == 0 && args[0] != "--help")) return cmd_editor(args, out, err);
    const std::string& cmd = args[0];
    std::vector<std::string> rest(args.begin() + 1, args.end());
    if (cmd == "render") return cmd_render(rest, out, err);
    if (cmd == "bench") return cmd_bench(rest, out, err);
    if (cmd == "params") return cmd_params(rest, out, err);
    if (cmd == "preset") return cmd_preset(rest, out, err);
    if (cmd == "shaders") return cmd_shaders(rest, out, err);
    if (cmd == "model") return cmd_model(rest, out, err);
    if (cmd == "groom") return cmd_groom(rest, out, err);
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
        out << kUsageText;
        return kOk;
    }
    err << "furlab: unknown command '" << cmd << "'\n" << kUsageText;
    return kUsage;
}

}  // namespace furlab::cli
