// editor_preview.cpp: the Editor's preview and screenshots: the size the preview is
// drawn at this frame (smaller while the artist interacts on a slow renderer,
// preview_scale.hpp), the camera's framing of the part of the window the panels leave
// free, the draw into the offscreen target (only when what it shows can have changed)
// and its blit to the window, the F12 / Shift+F12 / --screenshot pictures, and the
// --test-events line on the frame rate while the artist interacts.
#include "app/editor/editor.hpp"

#include "assets/image_io.hpp"
#include "ui/view_area.hpp"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

namespace furlab::cli {

namespace {

// How often the maps' files are looked at (a stat each): the paint program's save
// shows within this, and an idle editor does not stat them every frame. The rate of
// ShaderWatch's polling fallback (live/shader_watch.cpp), which maps have no inotify
// beside.
constexpr double kMapPoll = 0.1;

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

// Two F12s within one second must not overwrite the first picture: the second gets
// "-2", the third "-3", as a file manager names copies.
std::string timestamped_name() {
    std::time_t now = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "furlab-%Y%m%d-%H%M%S", std::localtime(&now));
    std::string name = std::string(buf) + ".png";
    std::error_code ec;
    for (int n = 2; std::filesystem::exists(name, ec) && n < 1000; ++n)
        name = std::string(buf) + "-" + std::to_string(n) + ".png";
    return name;
}

}  // namespace

float Editor::update_preview_scale() {
    const ImGuiIO& io = ImGui::GetIO();
    // A widget being dragged or typed into (a focused text field that is only looked
    // at is not), or the camera being moved in the view.
    const bool interacting = (ImGui::IsAnyItemActive() && (ImGui::IsAnyMouseDown() || asked_.keys)) ||
                             (!io.WantCaptureMouse && (ImGui::IsAnyMouseDown() || io.MouseWheel != 0.0f));
    // Only a frame that drew the preview at full size tells what one costs (a still
    // look's frames draw none).
    const float scale =
        preview_.scale.update(interacting, glfwGetTime(), preview_.drew_full ? stats_.last_ms() : 0.0f);
    preview_.interacting = interacting;
    preview_.scale_now = scale;
    if (scale < 1.0f && !preview_.told_scale) {  // once a session: why the preview is softer while dragging
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "full frames take %.0f ms here: the preview is drawn at %.0f%% while you interact "
                      "(the Stats window, F2, turns this off)",
                      preview_.scale.full_frame_ms(), 100.0f * scale);
        err_ << buf << "\n";
        preview_.told_scale = true;
    }
    return scale;
}

// --test-events: the frame rate while the artist drags, orbits or types, over about a
// second of frames each (the Stats window's figure is a mean of the last 120 frames,
// mostly still ones at a few fps); for measuring by hand what an interaction costs.
// A sum and a line a second: nothing a frame would notice.
void Editor::tell_interaction_stats(float frame_ms) {
    auto& t = told_.interaction;
    if (!preview_.interacting) {
        t = {};
        return;
    }
    ++t.frames;
    t.ms += frame_ms;
    if (t.ms < 1000.0f) return;
    const float mean = stats_.mean_ms();
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "interaction%s %d frames in %.0f ms: %.2f fps, %.1f ms a frame, preview at %.0f%%; stats window %.2f fps",
                  groom_.doc.painting() ? " (painting)" : "", t.frames, t.ms, 1000.0f * t.frames / t.ms, t.ms / t.frames, 100.0f * preview_.scale_now,
                  mean > 0 ? 1000.0f / mean : 0.0f);
    test_event(buf);
    t = {};
}

// The model sits in the middle of the part of the window the side panels leave free,
// and moves there smoothly when a panel opens, closes or is resized; F (and a new
// model) frame it for that part.
void Editor::update_view(double now) {
    auto as_panel = [](const WidgetRect& r) { return PanelRect{r.min.x, r.min.y, r.max.x, r.max.y}; };
    std::vector<PanelRect> side_panels{as_panel(panel_rect_)};
    if (shaders_.show_editor) side_panels.push_back(as_panel(shaders_.editor.window));
    const FreeSpan free = free_span(static_cast<float>(fb_w_), static_cast<float>(fb_h_), side_panels);
    const float shift_goal = center_shift(free, static_cast<float>(fb_w_));
    if (asked_.reframe) {
        view_.camera = renderer_->default_camera(params_, free.width() / static_cast<float>(fb_h_));
        view_.camera.shift.x = shift_goal;
        view_.framed_model = model_key(params_);
        view_.framed_length = fur_reach(params_);
        test_event("view framed");
    }
    // Where the last session left it; once its model is in (and framed), not on the sphere.
    if (view_.pending_camera && !(models_.loading && models_.loading->startup)) {
        view_.camera.target = view_.pending_camera->target;
        view_.camera.yaw = view_.pending_camera->yaw;
        view_.camera.pitch = view_.pending_camera->pitch;
        view_.camera.distance = view_.pending_camera->distance;
        view_.pending_camera.reset();
    }
    const float follow = static_cast<float>(std::min(1.0, 10.0 * std::max(0.0, now - view_.shift_time)));
    view_.camera.shift.x += (shift_goal - view_.camera.shift.x) * follow;
    // Settled within a tenth of a pixel: exactly there, so a still look stops redrawing.
    if (std::abs(shift_goal - view_.camera.shift.x) * static_cast<float>(fb_w_) < 0.2f)
        view_.camera.shift.x = shift_goal;
    view_.shift_time = now;
    update_fur_reach(free);
}

// Fur grown longer since the framing (the `length` slider) can reach past the part of
// the window the model is framed in; F frames it again. A zoom by hand is not a
// reason to say so: only a length longer than the framing's.
void Editor::update_fur_reach(const FreeSpan& free) {
    static const std::string kText = "Fur reaches past the view: press F to reframe";
    const Renderer::Sphere s = renderer_->model_sphere(params_);
    const float w = static_cast<float>(fb_w_), h = static_cast<float>(fb_h_);
    const glm::mat4 view_proj = view_.camera.projection(w / h) * view_.camera.view();
    const glm::vec3 center(view_.model * glm::vec4(s.center, 1.0f));
    const float reach = fur_reach(params_);  // the longest visible coat's
    const bool past = reach > view_.framed_length &&
                      !sphere_in_view(view_proj, center, s.radius + reach,
                                      glm::vec2(2.0f * free.x0 / w - 1.0f, -1.0f), glm::vec2(2.0f * free.x1 / w - 1.0f, 1.0f));
    if (past == view_.fur_past_view) return;
    view_.fur_past_view = past;
    if (past) {
        say(kText, {}, 1e9);  // until the fur is back inside (or another message)
        test_event("fur past view");
    } else {
        if (status_.text == kText) status_.until = 0;
        test_event("fur inside view");
    }
}

bool Editor::map_saved(double now) {
    if (now < preview_.next_map_poll) return false;
    preview_.next_map_poll = now + kMapPoll;
    if (!assets_.maps_changed(params_)) return false;
    reload_groom_sources();  // a painted map saved by another program: painting goes on from it
    return true;
}

// The renderer draws into an offscreen target (the window's size, or smaller while
// interacting), copied, and scaled up if smaller, to the window.
void Editor::draw_preview(double now, float scale) {
    Preview& p = preview_;
    const int pw = std::max(1, static_cast<int>(std::lround(fb_w_ * scale)));
    const int ph = std::max(1, static_cast<int>(std::lround(fb_h_ * scale)));
    if (p.asked_w != pw || p.asked_h != ph) {
        p.asked_w = pw;
        p.asked_h = ph;
        p.drawn.valid = false;
        std::string e;
        p.target_ok = p.target.create(pw, ph, e);
        if (!p.target_ok) {
            // Said once per size; tried again when the window (or the scale) changes.
            say("no preview at " + std::to_string(pw) + "x" + std::to_string(ph) + ": " + e, {}, 5.0);
            err_ << "furlab: " << status_.text << "\n";
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w_, fb_h_);
    if (!p.target_ok) {  // nothing to show but the panels
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        p.drew_full = false;
        return;
    }
    // Drawn again only when what it shows can have changed: the look, the view, the
    // model's turn, the fur's lag, the shaders, a map saved by a paint program (its
    // file's time and size, looked at every kMapPoll seconds), or the time for a look
    // that moves with it. A still look then costs one frame, and the panel answers at
    // ImGui's speed.
    const MotionLag lag = motion_.dynamics.lag();
    Look shown = groom_look(shown_look(params_, coats_));  // a soloed coat alone; the painted maps
    shown.scene.animation_time = static_cast<float>(motion_.timeline.position);  // the strip's, playing or not
    shown.scene.animation_speed = motion_.timeline.playing ? motion_.timeline.speed : 0.0f;
    if (!p.drawn.valid || p.drawn.groom != groom_.doc.revision() || renderer_->animated(shown) || motion_.timeline.playing ||
        !exactly_equal(shown, p.drawn.params) ||
        !(view_.camera == p.drawn.camera) || view_.model != p.drawn.model || !(lag == p.drawn.lag) ||
        map_saved(now)) {
        assets_.prepare(shown, nullptr, nullptr, false);  // its maps, again if saved since; never the model
        renderer_->draw(at_clip_time(shown, now - t_start_), view_.camera, now - t_start_, p.target, view_.model, lag);
        p.drawn = {shown, view_.camera, view_.model, lag, groom_.doc.revision(), true};
        ++p.draws;
        p.drew_full = scale >= 1.0f;
        // What the frame could not do (a model or map that does not load: the rest
        // of the look still applies), said once until it changes.
        if (renderer_->notes() != p.notes) {
            p.notes = renderer_->notes();
            for (const std::string& n : p.notes) err_ << "furlab: " << n << "\n";
            if (!p.notes.empty()) say(p.notes.front(), {}, 8.0);
            test_event(p.notes.empty() ? std::string("preview notes cleared") : "preview note " + p.notes.front());
        }
    } else {
        p.drew_full = false;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, p.target.framebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, pw, ph, 0, 0, fb_w_, fb_h_, GL_COLOR_BUFFER_BIT,
                      pw == fb_w_ && ph == fb_h_ ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w_, fb_h_);
}

// F12 and Shift+F12 say what they wrote in the status line and on stderr (with the
// full path in the tooltip), or why they could not.
void Editor::tell_screenshot(bool ok, const std::string& what, const std::string& error) {
    const std::string text = ok ? "saved " + what : "screenshot failed: " + error;
    std::error_code ec;
    say(text, ok ? std::filesystem::absolute(what.substr(0, what.find(' ')), ec).string() : "", 4.0);
    err_ << "furlab: " << text << "\n";
    if (ok) test_event("saved " + what.substr(0, what.find(' ')));
}

// F12: the preview alone, so with the model in its middle rather than beside where
// the panels were, at the window's full size whatever the preview is drawn at now.
void Editor::take_preview_screenshot(double now) {
    if (!asked_.screenshot_preview) return;
    Camera centred = view_.camera;
    centred.shift = glm::vec2(0.0f);
    RenderTarget full;
    std::string name = timestamped_name(), e;
    bool ok = full.create(fb_w_, fb_h_, e);
    if (ok) {
        const Look shown = groom_look(shown_look(params_, coats_));
        assets_.prepare(shown, nullptr, nullptr, false);
        renderer_->draw(at_clip_time(shown, now - t_start_), centred, now - t_start_, full, view_.model,
                        motion_.dynamics.lag());
        ok = write_png(name, full.read_pixels(), e);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w_, fb_h_);
    tell_screenshot(ok, name + " (preview)", e);
}

// Shift+F12 and --screenshot: the window as shown, panels included.
void Editor::take_window_screenshot() {
    // Not before the preset list (made off the frame loop) is in the picture.
    const bool list_in = !presets_.scanning && list_.arrived >= 0 && frame_ >= list_.arrived + 2;
    // Nor before the look's model file (imported on the worker) is.
    const bool run_done = !opts_.screenshot.empty() && frame_ >= opts_.cli.frames && list_in && !models_.loading;
    if (!asked_.screenshot_ui && !run_done) return;
    std::string name = opts_.screenshot.empty() ? timestamped_name() : opts_.screenshot, e;
    bool ok = write_png(name, read_window(fb_w_, fb_h_), e);
    if (!opts_.screenshot.empty()) {
        if (ok)
            out_ << "wrote " << name << " (" << fb_w_ << "x" << fb_h_ << ", " << frame_ << " frames, the preview drawn "
                 << preview_.draws << (preview_.draws == 1 ? " time)\n" : " times)\n");
        else err_ << "furlab: " << e << "\n";
        exit_code_ = ok ? kOk : kBadInput;
        glfwSetWindowShouldClose(window_->handle(), GLFW_TRUE);
    } else {
        tell_screenshot(ok, name + " (with panel)", e);
    }
}

}  // namespace furlab::cli
