// editor.cpp: the editor window and its frame loop (see header).
#include "app/editor/editor.hpp"

#include "app/cli/cli_args.hpp"
#include "app/editor/config_dir.hpp"
#include "app/editor/input_queue.hpp"
#include "app/editor/preview_scale.hpp"
#include "live/shader_documents.hpp"
#include "live/shader_reload.hpp"
#include "live/shader_snapshot.hpp"
#include "live/shader_watch.hpp"
#include "renderer/image_io.hpp"
#include "renderer/renderer.hpp"
#include "renderer/shader_files.hpp"
#include "ui/edit_history.hpp"
#include "presets/preset.hpp"
#include "ui/param_panel.hpp"
#include "ui/preset_panel.hpp"
#include "ui/quit_dialog.hpp"
#include "ui/shader_editor_panel.hpp"
#include "ui/stats_panel.hpp"
#include "ui/view_area.hpp"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <fstream>

namespace furlab::cli {
namespace {

const char* kHelp =
    "usage: furlab [--model sphere|teapot] [--preset FILE] [--set key=value ...] [--shaders DIR] [--size WxH]\n"
    "              [--edit SHADER] [--screenshot FILE.png [--frames N]]\n"
    "Opens the editor: the fur preview with a panel of every parameter.\n"
    "  mouse: left-drag orbits, Shift+left-drag turns the model, middle/right-drag pans,\n"
    "         wheel zooms;  F frames the model;  F2 shows stats;  F3 the shader editor\n"
    "         (Ctrl+S saves and rebuilds);  Ctrl+Z / Ctrl+Shift+Z /\n"
    "         Ctrl+Y undo and redo;  F12 saves a screenshot of the preview (Shift+F12:\n"
    "         with the panel) in the working directory;  Ctrl+Q quits (asking first\n"
    "         about unsaved shader edits or look).\n"
    "  --edit SHADER      open SHADER of the shader folder (e.g. lighting.glsl) in the shader editor\n"
    "  --screenshot FILE  draw N frames (default 10), save the window with the panel, exit\n";

struct WindowConfig {
    int width = 1280, height = 800;
};

WindowConfig load_window_config(const std::filesystem::path& file) {
    WindowConfig c;
    std::ifstream in(file);
    if (!in) return c;
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_object()) {
        c.width = std::clamp(j.value("width", c.width), 320, 8192);
        c.height = std::clamp(j.value("height", c.height), 240, 8192);
    }
    return c;
}

void save_window_config(const std::filesystem::path& file, int w, int h) {
    // Written beside and renamed over, so a crash never leaves half a file.
    std::filesystem::path tmp = file;
    tmp += ".tmp";
    {
        std::ofstream out(tmp);
        out << nlohmann::json{{"width", w}, {"height", h}}.dump(2) << "\n";
        if (!out) return;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
}

// The window's back buffer (what is about to be shown, panel included).
Image read_window(int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    img.rgba.resize(static_cast<size_t>(width) * height * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    flip_rows(img);
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    return img;
}

std::string timestamped_name() {
    std::time_t now = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "furlab-%Y%m%d-%H%M%S.png", std::localtime(&now));
    return buf;
}

// The key presses of this frame, in order, for the editor's own shortcuts: ImGui
// 1.86 reads the keyboard as a state per frame, so a tap shorter than a frame (easy
// at a few fps on a software rasteriser) would be lost if read from ImGui.
struct KeyPress {
    int key;
    int mods;
};
std::vector<KeyPress> g_key_presses;
// ImGui's own keys and characters (text fields), paced to its frames (input_queue.hpp).
InputQueue g_input;
GLFWkeyfun g_imgui_on_key = nullptr;
GLFWcharfun g_imgui_on_char = nullptr;

void on_key(GLFWwindow*, int key, int scancode, int action, int mods) {
    g_input.key(key, scancode, static_cast<InputQueue::Action>(action), mods);
}

void on_char(GLFWwindow*, unsigned int codepoint) { g_input.character(codepoint); }

void deliver_input(GLFWwindow* window) {
    g_input.deliver(
        [&](int key, int scancode, int action, int mods) {
            if (action == GLFW_PRESS) g_key_presses.push_back({key, mods});
            g_imgui_on_key(window, key, scancode, action, mods);
        },
        [&](unsigned int c) { g_imgui_on_char(window, c); });
}

// Files dropped on the window, loaded as presets by the frame loop.
std::vector<std::string> g_dropped;

void on_drop(GLFWwindow*, int count, const char** paths) {
    for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
}

// The user's presets: $XDG_DATA_HOME/furlab/presets (default ~/.local/share/...).
std::filesystem::path user_preset_dir() {
    std::filesystem::path base;
    if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) base = xdg;
    else if (const char* home = std::getenv("HOME"); home && *home) base = std::filesystem::path(home) / ".local/share";
    else return {};
    return base / "furlab" / "presets";
}

std::filesystem::path library_dir() {
    for (const char* d : {FURLAB_SOURCE_PRESET_DIR, FURLAB_INSTALL_PRESET_DIR})
        if (std::filesystem::is_directory(d)) return d;
    return {};
}

std::vector<PresetEntry> scan_presets() {
    std::vector<PresetEntry> out;
    for (auto [dir, library] : {std::pair{library_dir(), true}, std::pair{user_preset_dir(), false}}) {
        std::error_code ec;
        if (dir.empty() || !std::filesystem::is_directory(dir, ec)) continue;
        std::vector<std::filesystem::path> files;
        for (const auto& e : std::filesystem::directory_iterator(dir, ec))
            if (e.path().extension() == ".json") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            PresetLoad l = load_preset_file(f.string());
            out.push_back({l.ok && !l.preset.name.empty() ? l.preset.name : f.stem().string(), f.string(), library});
        }
    }
    return out;
}

// A file name for a preset name: letters, digits and dashes.
std::string slug(const std::string& name) {
    std::string s;
    for (char c : name) {
        if (std::isalnum(static_cast<unsigned char>(c))) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        else if (!s.empty() && s.back() != '-') s += '-';
    }
    while (!s.empty() && s.back() == '-') s.pop_back();
    return s.empty() ? "preset" : s;
}

struct Orbit {
    Camera camera;
    glm::mat4 model{1.0f};
};

}  // namespace

int cmd_editor(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    // --screenshot is the editor's own flag; the shared parser knows the rest.
    std::string screenshot, edit;
    std::vector<std::string> rest;
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--screenshot" || args[i] == "--edit") {
            if (i + 1 >= args.size()) {
                err << "furlab: option '" << args[i] << "' needs a file name\n";
                return kUsage;
            }
            (args[i] == "--edit" ? edit : screenshot) = args[i + 1];
            ++i;
        } else {
            rest.push_back(args[i]);
        }
    }
    Options opts;
    opts.frames = 10;
    opts.width = 0;
    int rc = parse_options(rest, {"--model", "--set", "--preset", "--shaders", "--size", "--frames"}, "editor", opts, err);
    if (rc != kOk) return rc;
    if (opts.help) {
        out << kHelp;
        return kOk;
    }
    std::string error;
    auto shader_dir = find_shader_dir(opts.shader_dir, error);
    if (!shader_dir) {
        err << "furlab: " << error << "\n";
        return kBadInput;
    }

    if (!glfwInit()) {
        err << "furlab: no display to open the editor on (is DISPLAY set?); "
               "'furlab render --out FILE.png' renders headless\n";
        return kBadInput;
    }
    const std::filesystem::path config = config_dir();
    WindowConfig wc = config.empty() ? WindowConfig{} : load_window_config(config / "window.json");
    if (opts.width > 0) {
        wc.width = opts.width;
        wc.height = opts.height;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(wc.width, wc.height, "furlab", nullptr, nullptr);
    if (!window) {
        err << "furlab: cannot open an OpenGL 3.3 core window\n";
        glfwTerminate();
        return kBadInput;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    glfwSetDropCallback(window, on_drop);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    const std::string ini = config.empty() ? std::string() : (config / "imgui.ini").string();
    io.IniFilename = ini.empty() ? nullptr : ini.c_str();
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    // Ours in front of the backend's key and character callbacks; the queue feeds them.
    g_imgui_on_key = glfwSetKeyCallback(window, on_key);
    g_imgui_on_char = glfwSetCharCallback(window, on_char);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    std::vector<ShaderDiagnostic> diags;
    std::unique_ptr<Renderer> renderer = Renderer::create(*shader_dir, diags);
    const std::vector<ShaderDiagnostic> start_errors =
        renderer ? std::vector<ShaderDiagnostic>{} : unique_diagnostics(diags);
    for (const ShaderDiagnostic& d : start_errors) err << d.to_string() << "\n";
    // A folder that does not build: draw with its last good copy (shader_snapshot.hpp)
    // and let the artist fix it here; without a copy there is nothing to draw with.
    const std::filesystem::path snapshot = config.empty() ? std::filesystem::path()
                                                          : shader_snapshot_dir(config, *shader_dir);
    bool on_snapshot = false;
    if (!renderer && !snapshot.empty()) {
        if (auto copy = find_shader_snapshot(snapshot)) {
            std::vector<ShaderDiagnostic> copy_diags;
            renderer = Renderer::create(*copy, copy_diags);
            on_snapshot = renderer != nullptr;
            if (on_snapshot)
                err << "furlab: the shaders in " << shader_dir->string()
                    << " do not build (see above); drawing with the last good copy of them (" << copy->string()
                    << ") until they do\n";
        }
    }
    auto keep_good_copy = [&] {
        std::string e;
        if (!snapshot.empty() && !save_shader_snapshot(*shader_dir, snapshot, e))
            err << "furlab: warning: no last good copy of the shaders kept: " << e << "\n";
    };
    int exit_code = kOk;
    if (!renderer) {
        err << "furlab: the shaders in " << shader_dir->string() << " do not build (see above)\n";
        exit_code = kBadInput;
    } else if (!on_snapshot) {
        keep_good_copy();
    }

    ShaderWatch watch(*shader_dir);
    std::vector<ShaderDiagnostic> shader_errors;  // of the last failed reload, shown until fixed
    ShaderEditorState shader_editor;
    refresh_documents(shader_editor, *shader_dir);
    bool show_shader_editor = false;
    if (on_snapshot) {
        // Straight to the first error, in the shader editor.
        shader_errors = start_errors;
        set_marks(shader_editor, start_errors);
        show_shader_editor = true;
        std::string e;
        if (!start_errors.empty()) show_document(shader_editor, start_errors.front().file, start_errors.front().line, e);
        shader_editor.messages = {"These shaders do not build: furlab is drawing with their last good copy until "
                                  "they do. Fix and save (Ctrl+S)."};
    }
    if (!edit.empty()) {
        // A name in the shader folder, or a path to one of its files.
        std::string e;
        int index = show_document(shader_editor, (*shader_dir / edit).string(), 0, e);
        if (index < 0 && e.empty()) index = show_document(shader_editor, edit, 0, e);
        if (index >= 0) show_shader_editor = true;
        else if (!e.empty()) err << "furlab: --edit: " << e << "\n";
        else err << "furlab: --edit: " << edit << " is not a shader file of " << shader_dir->string() << "\n";
    }
    // A reload not yet on screen: when its save happened and how long each part took,
    // reported after the first frame drawn with it.
    struct PendingReload {
        double event = -1, detected = 0, validate_ms = 0, build_ms = 0;
        bool from_save = false;  // the shader editor's own save, not a file event
    } reload_pending;
    FurParams params = opts.params;
    EditHistory history;
    PanelState panel;
    PresetPanelState presets;
    presets.entries = scan_presets();
    FurParams saved_params = params;  // what the unsaved marker compares with
    if (!opts.preset.empty()) {
        // The marker then shows the --set changes on top of the preset; a library
        // preset is never saved over (Save becomes Save As).
        PresetLoad l = load_preset_file(opts.preset);
        presets.current_name = l.preset.name.empty() ? "untitled" : l.preset.name;
        const std::string lib = library_dir().string();
        const bool library = !lib.empty() && std::filesystem::absolute(opts.preset).string().rfind(
                                                 std::filesystem::absolute(lib).string(), 0) == 0;
        presets.current_path = library ? "" : opts.preset;
        if (l.ok) saved_params = l.preset.params;
    }
    FrameStats stats;
    bool show_stats = true;
    const std::string gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    RenderTarget preview;
    Orbit view;
    int framed_model = -1;
    double shift_time = 0;  // when the view's shift last moved towards the free span
    PreviewScale preview_scale;
    // What the preview target holds (see the draw below).
    struct DrawnPreview {
        FurParams params;
        Camera camera;
        glm::mat4 model{1.0f};
        bool valid = false;
    } drawn;
    int preview_draws = 0;
    bool drew_full_preview = false;  // by the last frame, at the window's size
    bool told_preview_scale = false;
    std::string message;
    double message_until = 0;
    int frame = 0;
    auto t_prev = std::chrono::steady_clock::now();
    const double t_start = glfwGetTime();

    QuitDialogState quit;
    bool quit_confirmed = false;
    // A close (the window's button, Ctrl+Q) with unsaved shader edits or look is held
    // back while the quit dialog asks; --screenshot runs close without asking.
    auto hold_close = [&] {
        if (quit_confirmed || !screenshot.empty()) return false;
        quit.shader_files.clear();
        for (const ShaderDocument& d : shader_editor.docs)
            if (d.dirty()) quit.shader_files.push_back(d.name);
        quit.look_unsaved = !equal_as_saved(params, saved_params);
        quit.look_name = presets.current_name;
        if (quit.shader_files.empty() && !quit.look_unsaved) return false;
        glfwSetWindowShouldClose(window, GLFW_FALSE);
        quit.open = true;
        return true;
    };

    while (renderer) {
        glfwPollEvents();
        if (glfwWindowShouldClose(window) && !hold_close()) break;
        int fb_w = 0, fb_h = 0;
        glfwGetFramebufferSize(window, &fb_w, &fb_h);
        if (fb_w <= 0 || fb_h <= 0) {  // minimised
            glfwWaitEvents();
            continue;
        }
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        deliver_input(window);
        ImGui::NewFrame();

        // The camera frames the model when it changes (and on F), once this frame's
        // panels say how much of the window is free (below).
        bool reframe = params.model != framed_model;
        if (!io.WantCaptureMouse) {
            ImVec2 d = io.MouseDelta;
            if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && io.KeyShift) {
                // Turn the model itself, so motion-driven effects have something to follow.
                glm::mat4 turn = glm::rotate(glm::mat4(1.0f), d.x * 0.01f, glm::vec3(0, 1, 0));
                turn = glm::rotate(turn, d.y * 0.01f, glm::vec3(1, 0, 0));
                view.model = turn * view.model;
            } else if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
                view.camera.yaw -= d.x * 0.008f;
                view.camera.pitch = std::clamp(view.camera.pitch + d.y * 0.008f, -1.5f, 1.5f);
            } else if (ImGui::IsMouseDown(ImGuiMouseButton_Middle) || ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
                glm::mat4 v = view.camera.view();
                glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]);
                float scale = view.camera.distance * 0.0015f;
                view.camera.target += (-d.x * right + d.y * up) * scale;
            }
            if (io.MouseWheel != 0.0f)
                view.camera.distance = std::clamp(view.camera.distance * std::pow(0.9f, io.MouseWheel), 0.3f, 50.0f);
        }
        bool screenshot_preview = false, screenshot_ui = false, save_shortcut = false;
        const bool keys_this_frame = !g_key_presses.empty();
        for (const KeyPress& k : g_key_presses) {
            const bool ctrl = k.mods & GLFW_MOD_CONTROL, shift = k.mods & GLFW_MOD_SHIFT;
            if (k.key == GLFW_KEY_F12) (shift ? screenshot_ui : screenshot_preview) = true;
            if (k.key == GLFW_KEY_S && ctrl) save_shortcut = true;
            if (k.key == GLFW_KEY_Q && ctrl) glfwSetWindowShouldClose(window, GLFW_TRUE);
            if (k.key == GLFW_KEY_F3) show_shader_editor = !show_shader_editor;
            if (k.key == GLFW_KEY_Z || k.key == GLFW_KEY_Y)
                apply_undo_shortcut(k.key == GLFW_KEY_Z ? 'Z' : 'Y', ctrl, shift, params, panel, history);
            if (io.WantTextInput || ctrl) continue;
            if (k.key == GLFW_KEY_F) reframe = true;
            if (k.key == GLFW_KEY_F2) show_stats = !show_stats;
        }
        g_key_presses.clear();

        // The panel.
        ImGui::SetNextWindowPos(ImVec2(static_cast<float>(fb_w) - 420.0f, 10.0f), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSize(ImVec2(410.0f, static_cast<float>(fb_h) - 20.0f), ImGuiCond_FirstUseEver);
        ImGui::Begin("furlab");
        const WidgetRect panel_rect = WidgetRect::of_current_window();
        ImGui::TextDisabled("undo %zu / %zu   (Ctrl+Z, Ctrl+Shift+Z)", history.position(), history.size());
        presets.unsaved = !equal_as_saved(params, saved_params);
        PresetAction action;
        if (ImGui::CollapsingHeader("presets", ImGuiTreeNodeFlags_DefaultOpen)) action = draw_preset_panel(presets);
        for (const std::string& path : g_dropped)
            if (action.kind == PresetAction::none) action = request_load(presets, path);
        g_dropped.clear();
        ImGui::Checkbox("shader editor (F3)", &show_shader_editor);
        draw_param_widgets(params, panel);
        draw_shader_param_widgets(params, renderer->shader_params(), renderer->shader_param_issues(), panel);
        ImGui::End();
        commit_edits(params, panel, history);

        // Preset actions: loading is one undo step; failures change nothing and say why.
        auto take = [&](const PresetLoad& l, const std::string& path, bool user_file) {
            presets.messages = l.warnings;
            presets.messages.insert(presets.messages.end(), l.errors.begin(), l.errors.end());
            if (!l.ok) return;
            history.record(params, l.preset.params);
            params = l.preset.params;
            panel.committed = params;
            saved_params = params;
            presets.current_name = l.preset.name.empty() ? "untitled" : l.preset.name;
            presets.current_path = user_file ? path : "";
            if (presets.messages.empty()) presets.messages.push_back("loaded " + path);
        };
        auto save_to = [&](const std::string& path, const std::string& name) {
            std::string e;
            Preset p{name, "", params};
            if (save_preset_file(path, p, e)) {
                saved_params = params;
                presets.current_name = name;
                presets.current_path = path;
                presets.messages = {"saved " + path};
                presets.entries = scan_presets();
            } else {
                presets.messages = {"not saved: " + e};
            }
        };
        switch (action.kind) {
        case PresetAction::load: {
            const bool library = action.path.rfind(library_dir().string(), 0) == 0 && !library_dir().empty();
            take(load_preset_file(action.path, params), action.path, !library);
            break;
        }
        case PresetAction::paste: {
            const char* text = ImGui::GetClipboardText();
            take(parse_preset(text ? text : "", params), "the clipboard", false);
            break;
        }
        case PresetAction::copy:
            ImGui::SetClipboardText(preset_to_json(Preset{presets.current_name, "", params}).c_str());
            presets.messages = {"copied the look to the clipboard"};
            break;
        case PresetAction::save: save_to(presets.current_path, presets.current_name); break;
        case PresetAction::save_as: {
            std::filesystem::path dir = user_preset_dir();
            std::error_code ec;
            if (dir.empty() || (std::filesystem::create_directories(dir, ec), ec)) {
                presets.messages = {"not saved: no folder for your presets (" + dir.string() + ")"};
                break;
            }
            save_to((dir / (slug(action.name) + ".json")).string(), action.name);
            break;
        }
        case PresetAction::none: break;
        }
        // The preview's size this frame: smaller while the artist interacts, when
        // full frames are slow (app/editor/preview_scale.hpp).
        // A widget being dragged or typed into (a focused text field that is only
        // looked at is not), or the camera being moved in the view.
        const bool interacting =
            (ImGui::IsAnyItemActive() && (ImGui::IsAnyMouseDown() || keys_this_frame)) ||
            (!io.WantCaptureMouse && (ImGui::IsAnyMouseDown() || io.MouseWheel != 0.0f));
        // Only a frame that drew the preview at full size tells what one costs (a still
        // look's frames draw none).
        const float scale =
            preview_scale.update(interacting, glfwGetTime(), drew_full_preview ? stats.last_ms() : 0.0f);
        std::string preview_note;
        if (scale < 1.0f) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "preview drawn at %.0f%% now", 100.0f * scale);
            preview_note = buf;
            if (!told_preview_scale) {  // once a session: why the preview is softer while dragging
                std::snprintf(buf, sizeof buf,
                              "full frames take %.0f ms here: the preview is drawn at %.0f%% while you interact "
                              "(the Stats window, F2, turns this off)",
                              preview_scale.full_frame_ms(), 100.0f * scale);
                err << buf << "\n";
                told_preview_scale = true;
            }
        }
        if (show_stats)
            draw_stats_window(stats, gl_renderer, params.shells, preview_note, &preview_scale.enabled, &show_stats);
        switch (draw_quit_dialog(quit)) {
        case QuitChoice::save_and_quit: {
            quit.messages.clear();
            for (ShaderDocument& d : shader_editor.docs) {
                std::string e;
                if (d.dirty() && !save_document(d, &watch, e)) quit.messages.push_back("not saved: " + e);
            }
            if (quit.messages.empty()) {
                quit_confirmed = true;
                glfwSetWindowShouldClose(window, GLFW_TRUE);
            }
            break;
        }
        case QuitChoice::quit:
            quit_confirmed = true;
            glfwSetWindowShouldClose(window, GLFW_TRUE);
            break;
        case QuitChoice::cancel:
        case QuitChoice::none: break;
        }
        const double now = glfwGetTime();
        // The in-app shader editor: its save goes through the same reload as a save
        // from another editor, and marks the file as seen so it reloads once.
        bool reload_now = false;
        if (show_shader_editor) {
            ShaderEditorAction act = draw_shader_editor(shader_editor, save_shortcut, &show_shader_editor);
            std::string e;
            ShaderDocument* doc = act.doc >= 0 ? &shader_editor.docs[static_cast<size_t>(act.doc)] : nullptr;
            switch (act.kind) {
            case ShaderEditorAction::open:
                shader_editor.messages.clear();
                if (!open_document(*doc, e)) shader_editor.messages = {"not opened: " + e};
                break;
            case ShaderEditorAction::save:
                if (save_document(*doc, &watch, e)) {
                    shader_editor.messages = {"saved " + doc->name};
                    reload_now = true;
                    reload_pending.event = now;
                    reload_pending.from_save = true;
                } else {
                    shader_editor.messages = {"not saved (the file on disk is unchanged): " + e};
                }
                break;
            case ShaderEditorAction::revert:
                shader_editor.messages = {revert_document(*doc, e) ? "reverted to " + doc->path : "not reverted: " + e};
                break;
            case ShaderEditorAction::take_disk:
                doc->text = doc->disk = *doc->disk_changed;
                doc->disk_changed.reset();
                break;
            case ShaderEditorAction::keep_mine:
                doc->disk = *doc->disk_changed;
                doc->disk_changed.reset();
                break;
            case ShaderEditorAction::none: break;
            }
        }
        // A shader file saved by another editor: the open document follows it (or
        // asks, when it has unsaved edits), then the shaders rebuild.
        for (const std::filesystem::path& changed : watch.poll(now)) {
            document_changed_on_disk(shader_editor, changed);
            if (!reload_now) {
                reload_now = true;
                reload_pending.event = watch.last_event_time();
                reload_pending.from_save = false;
            }
        }
        // A file that does not compile keeps the last good programs and shows its
        // file:line messages (and marks them in the shader editor) until it is fixed.
        if (reload_now) {
            reload_pending.detected = glfwGetTime();
            ReloadResult r = reload_shader_dir(*renderer, params, *shader_dir);
            drawn.valid = false;
            shader_errors = r.diagnostics;
            set_marks(shader_editor, r.diagnostics);
            for (const std::string& e : r.errors) err << e << "\n";
            if (r.ok) keep_good_copy();
            reload_pending.validate_ms = r.validate_ms;
            reload_pending.build_ms = r.build_ms;
            if (!r.ok) reload_pending.event = -1;
            message = r.ok ? "shaders reloaded" : "shaders not reloaded: see the errors";
            if (reload_pending.from_save) {
                const size_t n = r.diagnostics.size();
                if (shader_editor.messages.empty()) shader_editor.messages.emplace_back("saved");
                shader_editor.messages.back() +=
                    r.ok ? "; the shaders rebuilt with it"
                         : "; it does not build (" + std::to_string(n) + (n == 1 ? " problem" : " problems") +
                               ", marked below): the last good shaders keep drawing";
            }
        }
        // The shader editor lists the errors itself; otherwise they get a window.
        if (!shader_errors.empty() && !show_shader_editor) {
            ImGui::SetNextWindowPos(ImVec2(10.0f, static_cast<float>(fb_h) - 170.0f), ImGuiCond_FirstUseEver);
            ImGui::Begin("Shader errors", nullptr, ImGuiWindowFlags_NoFocusOnAppearing);
            ImGui::TextDisabled("The last good shaders keep drawing until these are fixed. Click one to edit it.");
            for (size_t i = 0; i < shader_errors.size(); ++i) {
                const ShaderDiagnostic& d = shader_errors[i];
                const std::string label = d.to_string() + "##err" + std::to_string(i);
                ImGui::PushTextWrapPos(0.0f);
                if (ImGui::Selectable(label.c_str())) {
                    std::string e;
                    if (show_document(shader_editor, d.file, d.line, e) >= 0) {
                        show_shader_editor = true;
                        ImGui::SetWindowFocus("Shader editor");
                    } else if (!e.empty()) {
                        show_shader_editor = true;
                        shader_editor.messages = {"not opened: " + e};
                    }
                }
                ImGui::PopTextWrapPos();
            }
            ImGui::End();
        }
        if (now < message_until) {
            ImGui::SetNextWindowPos(ImVec2(10.0f, static_cast<float>(fb_h) - 40.0f));
            // Never focused: a window that takes the focus when it appears would end
            // the typing in the shader editor (whose save shows this message).
            ImGui::Begin("##message", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                                                   ImGuiWindowFlags_NoNav);
            ImGui::TextUnformatted(message.c_str());
            ImGui::End();
        }
        ImGui::Render();

        // The model sits in the middle of the part of the window the side panels leave
        // free, and moves there smoothly when a panel opens, closes or is resized; F
        // (and a new model) frame it for that part.
        auto as_panel = [](const WidgetRect& r) { return PanelRect{r.min.x, r.min.y, r.max.x, r.max.y}; };
        std::vector<PanelRect> side_panels{as_panel(panel_rect)};
        if (show_shader_editor) side_panels.push_back(as_panel(shader_editor.window));
        const FreeSpan free = free_span(static_cast<float>(fb_w), static_cast<float>(fb_h), side_panels);
        const float shift_goal = center_shift(free, static_cast<float>(fb_w));
        if (reframe) {
            view.camera = renderer->default_camera(params, free.width() / static_cast<float>(fb_h));
            view.camera.shift.x = shift_goal;
            framed_model = params.model;
        }
        const float follow = static_cast<float>(std::min(1.0, 10.0 * std::max(0.0, now - shift_time)));
        view.camera.shift.x += (shift_goal - view.camera.shift.x) * follow;
        // Settled within a tenth of a pixel: exactly there, so a still look stops redrawing.
        if (std::abs(shift_goal - view.camera.shift.x) * static_cast<float>(fb_w) < 0.2f)
            view.camera.shift.x = shift_goal;
        shift_time = now;

        // The preview: the renderer draws into an offscreen target (the window's size,
        // or smaller while interacting), copied, and scaled up if smaller, to the window.
        const int pw = std::max(1, static_cast<int>(std::lround(fb_w * scale)));
        const int ph = std::max(1, static_cast<int>(std::lround(fb_h * scale)));
        if (preview.width() != pw || preview.height() != ph) {
            preview.create(pw, ph, error);
            drawn.valid = false;
        }
        // Drawn again only when what it shows can have changed: the look, the view,
        // the model's turn, the shaders, or the time for a look that moves with it.
        // A still look then costs one frame, and the panel answers at ImGui's speed.
        if (!drawn.valid || renderer->animated(params) || !exactly_equal(params, drawn.params) ||
            !(view.camera == drawn.camera) || view.model != drawn.model) {
            renderer->draw(params, view.camera, now - t_start, preview, view.model);
            drawn = {params, view.camera, view.model, true};
            ++preview_draws;
            drew_full_preview = scale >= 1.0f;
        } else {
            drew_full_preview = false;
        }
        glBindFramebuffer(GL_READ_FRAMEBUFFER, preview.framebuffer());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glBlitFramebuffer(0, 0, pw, ph, 0, 0, fb_w, fb_h, GL_COLOR_BUFFER_BIT,
                          pw == fb_w && ph == fb_h ? GL_NEAREST : GL_LINEAR);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fb_w, fb_h);
        if (screenshot_preview) {
            // The preview alone, so with the model in its middle rather than beside
            // where the panels were.
            // At the window's full size whatever the preview is drawn at now.
            Camera centred = view.camera;
            centred.shift = glm::vec2(0.0f);
            RenderTarget full;
            std::string name = timestamped_name(), e;
            bool ok = full.create(fb_w, fb_h, e);
            if (ok) {
                renderer->draw(params, centred, now - t_start, full, view.model);
                ok = write_png(name, full.read_pixels(), e);
            }
            message = ok ? "saved " + name + " (preview)" : "screenshot failed: " + e;
            message_until = now + 3.0;
        }
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        ++frame;
        if (screenshot_ui || (!screenshot.empty() && frame >= opts.frames)) {
            std::string name = screenshot.empty() ? timestamped_name() : screenshot, e;
            bool ok = write_png(name, read_window(fb_w, fb_h), e);
            if (!screenshot.empty()) {
                if (ok)
                    out << "wrote " << name << " (" << fb_w << "x" << fb_h << ", " << frame << " frames, the preview drawn "
                        << preview_draws << (preview_draws == 1 ? " time)\n" : " times)\n");
                else err << "furlab: " << e << "\n";
                exit_code = ok ? kOk : kBadInput;
                glfwSetWindowShouldClose(window, GLFW_TRUE);
            } else {
                message = ok ? "saved " + name + " (with panel)" : "screenshot failed: " + e;
                message_until = now + 3.0;
            }
        }
        glfwSwapBuffers(window);
        if (reload_pending.event >= 0) {
            // From the save (or the file event) to this frame, drawn with the new
            // programs, on screen; split into its parts.
            glFinish();
            const double done = glfwGetTime();
            const double total = (done - reload_pending.event) * 1000.0;
            const double waited = (reload_pending.detected - reload_pending.event) * 1000.0;
            const double frame_ms =
                total - waited - reload_pending.validate_ms - reload_pending.build_ms;
            char buf[240];
            std::snprintf(buf, sizeof buf,
                          "shaders reloaded: %.0f ms from %s to the first frame (until picked up %.0f, "
                          "glslang %.0f, GL build %.0f, the frame with them %.0f)",
                          total, reload_pending.from_save ? "the save" : "the file event", waited, reload_pending.validate_ms, reload_pending.build_ms,
                          frame_ms);
            message = buf;
            err << buf << "\n";
            reload_pending.event = -1;
        }
        auto t_now = std::chrono::steady_clock::now();
        stats.add(std::chrono::duration<float, std::milli>(t_now - t_prev).count());
        t_prev = t_now;
    }

    if (!config.empty() && screenshot.empty()) {
        int w = 0, h = 0;
        glfwGetWindowSize(window, &w, &h);
        save_window_config(config / "window.json", w, h);
    }
    renderer.reset();
    preview = RenderTarget();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return exit_code;
}

}  // namespace furlab::cli
