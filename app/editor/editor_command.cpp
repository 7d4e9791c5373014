// editor_command.cpp: cmd_editor, the editor's command line: its options (the shared
// parser's and the editor's own --screenshot, --edit, --test-events), its help, the
// shader folder, then the Editor (editor.hpp) for the rest.
#include "app/editor/editor.hpp"

#include "renderer/shader_files.hpp"
#include "ui/shortcuts.hpp"

namespace furlab::cli {

namespace {

const char* kEditorUsage =
    "usage: furlab [--model sphere|teapot|FILE] [--preset FILE] [--set key=value ...] [--shaders DIR] [--size WxH]\n"
    "              [--edit SHADER] [--screenshot FILE.png [--frames N]] [--test-events]\n"
    "Opens the editor: the fur preview with a panel of every parameter.\n";
const char* kEditorOptions =
    "  --edit SHADER      open SHADER of the shader folder (e.g. lighting.glsl) in the shader editor\n"
    "  --screenshot FILE  draw N frames (default 10), save the window with the panel, exit\n"
    "  --test-events      write 'furlab-event: ...' lines on stderr when the editor is ready for\n"
    "                     input, draws a frame, focuses the shader editor, saves a shader, opens\n"
    "                     the quit dialog (for scripts that drive the window, e.g. the tests)\n";

}  // namespace

int cmd_editor(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    // --screenshot, --edit and --test-events are the editor's own; the shared parser
    // knows the rest.
    EditorOptions opts;
    std::vector<std::string> rest;
    for (size_t i = 0; i < args.size(); ++i) {
        // "--edit x" and "--edit=x" alike, as the shared options take both.
        const std::string& a = args[i];
        const size_t eq = a.find('=');
        const std::string name = a.substr(0, eq);
        if (name == "--screenshot" || name == "--edit") {
            std::string value;
            if (eq != std::string::npos) {
                value = a.substr(eq + 1);
            } else if (i + 1 < args.size()) {
                value = args[++i];
            }
            if (value.empty()) {
                err << "furlab: option '" << name << "' needs a file name\n";
                return kUsage;
            }
            (name == "--edit" ? opts.edit : opts.screenshot) = value;
        } else if (args[i] == "--test-events") {
            opts.test_events = true;
        } else {
            rest.push_back(args[i]);
        }
    }
    opts.cli.frames = 10;
    opts.cli.width = 0;
    int rc = parse_options(rest, {"--model", "--set", "--preset", "--shaders", "--size", "--frames"}, "editor",
                           opts.cli, err);
    if (rc != kOk) return rc;
    if (opts.cli.help) {
        // The keys and mouse actions from the table the F1 help shows too.
        out << kEditorUsage << "  keys and mouse (F1 in the editor shows them too):\n"
            << shortcuts_as_text(4) << kEditorOptions;
        return kOk;
    }
    std::string error;
    auto shader_dir = find_shader_dir(opts.cli.shader_dir, error);
    if (!shader_dir) {
        err << "furlab: " << error << "\n";
        return kBadInput;
    }
    std::unique_ptr<Editor> editor = Editor::open(std::move(opts), *shader_dir, out, err, rc);
    return editor ? editor->run() : rc;
}

}  // namespace furlab::cli
