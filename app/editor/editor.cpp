// editor.cpp: the Editor's construction, frame loop and frame(), the panel and the
// small windows (stats, quit dialog) (see header). Each concern's update
// lives in its own file; this one only puts them in order.
#include "app/editor/editor.hpp"

#include "app/editor/config_dir.hpp"
#include "app/editor/window_config.hpp"
#include "io/printable.hpp"
#include "live/shader_folders.hpp"
#include "renderer/shader_files.hpp"
#include "ui/help_overlay.hpp"

#include <epoxy/gl.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <cstdio>
#include <utility>

namespace furlab::cli {

std::unique_ptr<Editor> Editor::open(EditorOptions options, const std::filesystem::path& shader_dir,
                                     std::ostream& out, std::ostream& err, int& rc) {
    const std::filesystem::path config = config_dir();
    WindowConfig wc = config.empty() ? WindowConfig{} : load_window_config(config / "window.json", err);
    if (options.cli.width > 0) {
        wc.width = options.cli.width;
        wc.height = options.cli.height;
    }
    std::string error;
    auto window = EditorWindow::open(wc.width, wc.height, config.empty() ? "" : (config / "imgui.ini").string(), error);
    if (!window) {
        err << "furlab: " << error << "\n";
        rc = kBadInput;
        return nullptr;
    }
    std::unique_ptr<Editor> e(new Editor(std::move(options), shader_dir, std::move(window), out, err));
    // The mouse's buttons join the keys' queue (a lambda here has the Editor's access).
    auto on_mouse = [](GLFWwindow* w, int button, int action, int) {
        InputQueue& q = static_cast<Editor*>(glfwGetWindowUserPointer(w))->input_;
        if (!q.knows_pointer()) {  // no move seen yet: where it is now is the best known
            double x = 0, y = 0;
            glfwGetCursorPos(w, &x, &y);
            q.pointer_at(x, y);
        }
        q.mouse_button(button, static_cast<InputQueue::Action>(action), glfwGetTime());
    };
    e->window_->route_input(e.get(), on_key, on_char, on_mouse, on_drop);
    // The pointer's moves, in order with the clicks (ImGui's back-end has no callback here).
    glfwSetCursorPosCallback(e->window_->handle(), [](GLFWwindow* w, double x, double y) {
        static_cast<Editor*>(glfwGetWindowUserPointer(w))->input_.pointer_at(x, y);
    });
    rc = e->exit_code_;
    return e;
}

Editor::Editor(EditorOptions options, std::filesystem::path shader_dir, std::unique_ptr<EditorWindow> window,
               std::ostream& out, std::ostream& err)
    : opts_(std::move(options)), shader_dir_(std::move(shader_dir)), config_(config_dir()), out_(out), err_(err),
      window_(std::move(window)) {
    gl_renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    start_shaders();
    params_ = opts_.cli.params;
    saved_params_ = params_;
    start_presets();
    start_session();
    start_look_model();
    if (!config_.empty()) {
        std::string e;
        std::vector<std::string> warnings;
        models_.browser.recent = load_recent_models(config_ / "recent_models.json", e, warnings);
        if (!e.empty()) err_ << "furlab: warning: the recent models are not offered: " << printable(e) << "\n";
        tell_file_warnings(warnings);
    }
    t_prev_ = std::chrono::steady_clock::now();
    t_start_ = glfwGetTime();
}

int Editor::run() {
    while (renderer_ && frame()) {
    }
    cancel_model_loads();  // the workers stop at their next progress report
    if (renderer_) end_session();
    if (!config_.empty() && opts_.screenshot.empty()) {
        WindowConfig wc;
        glfwGetWindowSize(window_->handle(), &wc.width, &wc.height);
        std::string e;
        if (!save_window_config(config_ / "window.json", wc, e))
            err_ << "furlab: warning: the window size is not kept: " << e << "\n";
    }
    return exit_code_;
}

bool Editor::frame() {
    GLFWwindow* window = window_->handle();
    glfwPollEvents();
    if (glfwWindowShouldClose(window) && !hold_close()) return false;
    glfwGetFramebufferSize(window, &fb_w_, &fb_h_);
    if (fb_w_ <= 0 || fb_h_ <= 0) {  // minimised
        glfwWaitEvents();
        return true;
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    deliver_input();
    ImGui::NewFrame();
    // Asked in the last frame's menu, so that every window, the panel too, sees it.
    reset_layout_ = std::exchange(reset_layout_next_, false);
    panel_.reset_columns = reset_layout_;
    // ImGui times a double-click in its frames; the queue by the clicks' own times.
    for (int b = 0; b < 5; ++b)
        if (input_.double_clicked(b)) ImGui::GetIO().MouseDoubleClicked[b] = true;

    update_input();
    update_popups();
    update_model_load();
    sync_groom();
    update_presets(draw_panel());
    apply_groom_steps();  // strokes undone or redone this frame (keys, menu)
    start_look_model();  // before anything draws the look
    const float scale = update_preview_scale();
    draw_stats(scale);
    draw_help();
    draw_motion();
    const double now = glfwGetTime();
    update_quit_dialog();
    update_export();
    update_motion(now);
    update_session(now);
    update_shaders(now);
    fit_windows();
    draw_status(now);
    ImGui::Render();

    update_view(now);
    draw_preview(now, scale);
    take_preview_screenshot(now);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++frame_;
    take_window_screenshot();
    glfwSwapBuffers(window);
    report_reload();
    report_model_frame();
    auto t_now = std::chrono::steady_clock::now();
    const float frame_ms = std::chrono::duration<float, std::milli>(t_now - t_prev_).count();
    stats_.add(frame_ms);
    t_prev_ = t_now;
    if (opts_.test_events) {
        tell_interaction_stats(frame_ms);
        char buf[96];
        std::snprintf(buf, sizeof buf, "frame %d drawn at %.3f s", frame_, glfwGetTime() - t_start_);
        test_event(buf);
        tell_layout();  // says "ready" once the layout has settled
    }
    return true;
}

PresetAction Editor::draw_panel() {
    place_next_window("furlab");
    // The scrollbar always: folding a group or "changed only" then never widens the
    // rows under the pointer (the reset arrows would move away from it).
    ImGui::Begin("furlab", nullptr, ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_AlwaysVerticalScrollbar);
    panel_rect_ = WidgetRect::of_current_window();
    if (ImGui::BeginMenuBar()) {
        if (ImGui::BeginMenu("View")) {
            if (ImGui::MenuItem("Export turntable...", "Ctrl+E")) asked_.export_dialog = true;
            if (ImGui::MenuItem("Export UV layout")) map_browser_.ask_uv_layout();
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("A PNG of the model's faces over its texture, at the map's size, to paint a map on");
            if (ImGui::MenuItem("Reset layout")) reset_layout_next_ = true;
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("Every window back to where it was on the first start, and the panel's name column to its first width");
            ImGui::MenuItem("Stats", "F2", &show_stats_);
            ImGui::MenuItem("Shader editor", "F3", &shaders_.show_editor);
            // Which shader folder is drawn with and edited: the program's own (edits
            // then go to a copy), or one of the artist's copies.
            const std::optional<std::filesystem::path> shipped = shipped_shader_dir();
            const bool on_shipped = is_shipped_shader_dir(shader_dir_);
            if (ImGui::MenuItem("Use shipped shaders", nullptr, on_shipped, shipped && !on_shipped))
                shaders_.switch_to = *shipped;
            for (const std::string& name : user_shader_folders(user_shader_root())) {
                const std::filesystem::path dir = user_shader_root() / name;
                const bool here = !on_shipped && shader_folder_name(shader_dir_, user_shader_root()) == name;
                if (ImGui::MenuItem(("Use my shaders: " + name).c_str(), nullptr, here, !here)) shaders_.switch_to = dir;
            }
            ImGui::MenuItem("Help", "F1", &show_help_);
            ImGui::EndMenu();
        }
        // At the right end of the menu bar, where help usually is.
        // The Groom mode's toolbar button: highlighted while on.
        if (groom_.on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        if (ImGui::SmallButton("Groom (G)")) set_groom_mode(!groom_.on);
        if (groom_.on) ImGui::PopStyleColor();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Paint comb, length, density and colour on the model (G)");
        panel_.group_rects["groom button"] = WidgetRect::of_last_item();
        ImGui::SetCursorPosX(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize("?").x -
                             2.0f * ImGui::GetStyle().FramePadding.x);
        if (ImGui::SmallButton("?")) show_help_ = !show_help_;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Every shortcut and mouse action (F1)");
        help_button_ = WidgetRect::of_last_item();
        ImGui::EndMenuBar();
    }
    if (asked_.find) panel_.focus_search = true;
    draw_groom_section();
    draw_param_search(panel_);
    ImGui::TextDisabled("undo %zu / %zu   (Ctrl+Z, Ctrl+Shift+Z)", history_.position(), history_.size());
    // Formatted (as saved) only when the look or what it was saved as changed since.
    presets_.unsaved = !presets_.look_as_saved.get(presets_.look_revision.observe(params_),
                                                   presets_.saved_revision.observe(saved_params_),
                                                   [&] { return same_look(params_, saved_params_); }) ||
                       groom_.doc.dirty();  // unsaved strokes
    // Room for the longest label ("Frequency variation") beside the widgets.
    const float item_width = -ImGui::GetFontSize() * 10.5f;
    // The model (the table's "scene" group) first, beside the presets: it is the first
    // choice of a look, not a detail at the bottom.
    ImGui::PushItemWidth(item_width);
    draw_param_widgets(params_, panel_, {ParamPart::only, "scene"});
    ImGui::PopItemWidth();
    draw_model_controls();
    PresetAction action;
    presets_shown_ = ImGui::CollapsingHeader("presets", ImGuiTreeNodeFlags_DefaultOpen);
    panel_.group_rects["presets"] = WidgetRect::of_last_item();
    if (presets_shown_) action = draw_preset_panel(presets_);
    for (const std::string& path : dropped_) {
        // A mesh is the model; anything else is offered to the presets (a .json).
        if (is_mesh_file_name(path)) start_model_load(path);
        else if (action.kind == PresetAction::none) action = request_load(presets_, path);
    }
    dropped_.clear();
    ImGui::Checkbox("shader editor (F3)", &shaders_.show_editor);
    ImGui::PushItemWidth(item_width);
    // The coats first: what an artist tunes most; then the light, motion and view.
    draw_coat_settings();
    draw_param_widgets(params_, panel_, {ParamPart::all_but, "scene", ParamPart::look});
    draw_shader_param_widgets(params_, renderer_->shader_params(), renderer_->shader_param_issues(), panel_);
    draw_search_outcome(panel_);
    ImGui::PopItemWidth();
    ImGui::End();
    update_map_browser();
    commit_edits(params_, panel_, history_);
    if (!panel_.message.empty()) say_warning(panel_.message, 8.0);
    panel_.message.clear();
    return action;
}

void Editor::draw_stats(float scale) {
    std::string preview_note;
    if (scale < 1.0f) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "preview drawn at %.0f%% now", 100.0f * scale);
        preview_note = buf;
    }
    // The passes are timed only while the window shows them, one frame in eight: a
    // timed frame finishes each pass before the next, which slows it (pass_timer.hpp).
    renderer_->set_pass_timing(show_stats_ && frame_ % 8 == 0);
    if (!show_stats_) return;
    PassMs passes;
    for (const PassTime& p : renderer_->pass_times()) passes.emplace_back(p.name, static_cast<float>(p.ms));
    place_next_window("Stats (F2)");
    draw_stats_window(stats_, gl_renderer_, params_.view.shells, preview_note, &preview_.scale.enabled, &show_stats_,
                      &stats_rect_, passes);
}

void Editor::draw_help() { draw_help_window(&show_help_); }

void Editor::update_quit_dialog() {
    GLFWwindow* window = window_->handle();
    switch (draw_quit_dialog(quit_)) {
    case QuitChoice::save_and_quit: {
        quit_.messages.clear();
        for (ShaderDocument& d : shaders_.editor.docs) {
            std::string e;
            if (d.dirty() && !save_document(d, shaders_.watch.get(), e)) quit_.messages.push_back("not saved: " + e);
        }
        if (quit_.look_unsaved && !save_look(quit_.new_name)) quit_.messages.push_back(status_.text);
        if (quit_.messages.empty()) {
            quit_confirmed_ = true;
            glfwSetWindowShouldClose(window, GLFW_TRUE);
        }
        break;
    }
    case QuitChoice::quit:
        quit_confirmed_ = true;
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
    case QuitChoice::cancel:
    case QuitChoice::none: break;
    }
    if (opts_.test_events && quit_.rects.count("save_and_quit")) {
        char buf[96];
        const ImVec2 c = quit_.rects["save_and_quit"].center();
        std::snprintf(buf, sizeof buf, "quit dialog save_and_quit at %.0f %.0f", c.x, c.y);
        if (told_.quit_button != buf) test_event(told_.quit_button = buf);
    }
}

void Editor::test_event(const std::string& what) {
    // Events name files and presets; on a terminal too, so escaped.
    if (opts_.test_events) err_ << "furlab-event: " << printable(what) << "\n" << std::flush;
}

}  // namespace furlab::cli
