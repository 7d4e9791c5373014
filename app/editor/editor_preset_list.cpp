// editor_preset_list.cpp: the Editor's preset list and its pictures. The folders are
// listed off the frame loop (a std::async task that also decodes the thumbnails; the
// list says "scanning..." until it arrives, polled once a frame, and --test-events
// says when it is drawn); the thumbnails become GL textures here, on the editor's
// side, and reach the panel as ImGui texture ids (ui/ makes no GL calls); a preset of
// the artist's gets a thumbnail rendered from the look when it is saved. Not the
// preset actions themselves (editor_presets.cpp).
#include "app/editor/editor.hpp"

#include "assets/image_io.hpp"

#include <epoxy/gl.h>

#include <cstdint>

namespace furlab::cli {

namespace {
constexpr int kThumbWidth = 320, kThumbHeight = 240;  // as the library's
}  // namespace

void Editor::scan_preset_list() {
    if (list_.scan.valid()) {  // one at a time: this one starts when that one is in
        list_.again = true;
        return;
    }
    presets_.scanning = presets_.entries.empty();  // a rescan keeps the old list on screen
    list_.scan = std::async(std::launch::async, [] {
        PresetList::Scan r;
        r.entries = scan_presets();
        for (const PresetEntry& e : r.entries) {
            std::string error;
            if (e.thumbnail.empty()) continue;
            if (std::optional<Image> img = read_png(e.thumbnail, error)) r.pictures.emplace(e.thumbnail, std::move(*img));
        }
        return r;
    });
}

void Editor::poll_preset_list() {
    if (!list_.scan.valid() || list_.scan.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    PresetList::Scan r = list_.scan.get();
    presets_.entries = std::move(r.entries);
    presets_.scanning = false;
    // New textures for the new pictures (a thumbnail saved over has new pixels).
    list_.textures.clear();
    presets_.thumbnails.clear();
    for (const auto& [path, img] : r.pictures) {
        gl::Texture t = gl::make_texture();
        glBindTexture(GL_TEXTURE_2D, t.get());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        // The OpenGL backend of ImGui reads an ImTextureID as the texture's name.
        presets_.thumbnails[path] = {reinterpret_cast<ImTextureID>(static_cast<intptr_t>(t.get())), img.width,
                                     img.height};
        list_.textures.push_back(std::move(t));
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    list_.tell = true;
    list_.arrived = frame_;
    if (list_.again) {
        list_.again = false;
        scan_preset_list();
    }
}

// --test-events, once the list that arrived has been drawn: each entry's place, and
// which entry's tooltip is showing when that changes.
void Editor::tell_preset_list() {
    if (presets_.hovered != told_.preset_hovered) {
        told_.preset_hovered = presets_.hovered;
        if (!presets_.hovered.empty()) test_event("preset tooltip " + presets_.hovered);
    }
    if (!list_.tell) return;
    for (const PresetEntry& e : presets_.entries)
        if (presets_shown_ && !presets_.rects.count(e.path)) return;  // not drawn yet
    list_.tell = false;
    char buf[64];
    for (const PresetEntry& e : presets_.entries) {
        if (!presets_.rects.count(e.path)) continue;  // under a closed header
        const ImVec2 c = presets_.rects[e.path].center();
        std::snprintf(buf, sizeof buf, " at %.0f %.0f", c.x, c.y);
        test_event("preset " + e.path + buf);
    }
    for (const char* key : {"save_as_name", "save_as", "description"}) {
        if (!presets_.rects.count(key)) continue;
        const ImVec2 c = presets_.rects[key].center();
        std::snprintf(buf, sizeof buf, " at %.0f %.0f", c.x, c.y);
        test_event(std::string("preset widget ") + key + buf);
    }
    test_event("presets listed " + std::to_string(presets_.entries.size()));
}

// The look from the current view's direction (as the artist sees it, so lit as they
// lit it), the whole model and its fur framed, centred, 320x240: the camera framed at
// the view's yaw and pitch for the model as it stands now, turntable turn included.
bool Editor::write_thumbnail(const std::string& preset_path, std::string& error) {
    if (!look_model_loading().empty()) {
        error = look_model_loading() + " is still loading";
        return false;
    }
    RenderTarget target;
    bool ok = target.create(kThumbWidth, kThumbHeight, error);
    if (ok) {
        const Camera c = renderer_->framed_camera(params_, static_cast<float>(kThumbWidth) / kThumbHeight,
                                                  view_.camera.yaw, view_.camera.pitch, view_.model);
        assets_.prepare(params_, nullptr, nullptr, false);
        renderer_->draw(params_, c, glfwGetTime() - t_start_, target, view_.model);
        ok = write_png(thumbnail_path(preset_path).string(), target.read_pixels(), error);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w_, fb_h_);
    return ok;
}

}  // namespace furlab::cli
