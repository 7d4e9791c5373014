// editor_groom.cpp: the Groom mode (G, or the panel's "Groom" button). The left mouse
// paints on the model with the brush of the panel's groom section; Alt+drag and the
// middle button still orbit. The brush is a circle on the surface under the cursor
// (a ray against the mesh, geometry/mesh_pick.hpp), its radius in model units ([ and
// ]). One undo step a stroke, in the settings' history, its texels kept here. Not
// here: the painted maps' files and how they are drawn (editor_groom_maps.cpp), the
// brushes (groom/), the panel's widgets (ui/groom_panel.cpp).
#include "app/editor/editor.hpp"

#include "geometry/mesh_pick.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <imgui.h>

#include <cstdio>

namespace furlab::cli {

void Editor::set_groom_mode(bool on) {
    if (groom_.on == on) return;
    if (!on && groom_.doc.painting()) end_groom_stroke();
    groom_.on = on;
    test_event(on ? "groom mode on" : "groom mode off");
    if (on) say("Groom: drag on the model to paint; Alt+drag or the middle button orbits; G leaves", {}, 6.0);
    if (on && opts_.test_events)  // where the model is on screen, for tests to paint on
        if (const std::optional<ModelOutline> o = model_outline(0.0f)) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "groom model at %.0f %.0f radius %.0f", o->cx, o->cy, o->radius);
            test_event(buf);
        }
}

// Where the cursor's ray meets the model, in the model's own space (the maps').
// Cast again only when the pointer, the view or the model moved: a still frame over
// a million triangles would otherwise pay 6 ms for the same answer.
void Editor::update_groom_hit(float mouse_x, float mouse_y) {
    const ImGuiIO& io = ImGui::GetIO();
    const float w = io.DisplaySize.x, h = io.DisplaySize.y;
    if (w < 1 || h < 1 || !groom_.surface) {
        groom_.hit.reset();
        groom_.hit_valid = false;  // a new surface is a new model: cast again on it
        return;
    }
    const glm::mat4 model = view_.model * renderer_->orientation(params_);
    const glm::mat4 to_screen = view_.camera.projection(w / h) * view_.camera.view() * model;
    const glm::vec2 at(mouse_x, mouse_y);
    if (groom_.hit_valid && to_screen == groom_.to_screen && at == groom_.hit_at) return;
    groom_.to_screen = to_screen;
    groom_.hit_at = at;
    groom_.hit_valid = true;
    const glm::mat4 inv = glm::inverse(groom_.to_screen);
    const glm::vec2 ndc(2.0f * mouse_x / w - 1.0f, 1.0f - 2.0f * mouse_y / h);
    const glm::vec4 a = inv * glm::vec4(ndc, -1.0f, 1.0f), b = inv * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 from = glm::vec3(a) / a.w, to = glm::vec3(b) / b.w;
    groom_.hit = pick_mesh(renderer_->cpu_mesh_for(params_), from, glm::normalize(to - from));
}

// This frame's left button in the view: paints (true), or leaves the camera alone.
bool Editor::groom_mouse(bool over_view) {
    const ImGuiIO& io = ImGui::GetIO();
    if (!groom_.on) return false;
    if (over_view) update_groom_hit(io.MousePos.x, io.MousePos.y);
    else {
        groom_.hit.reset();
        groom_.hit_valid = false;
    }
    const bool orbit = io.KeyAlt || io.KeyShift;
    const bool down = ImGui::IsMouseDown(ImGuiMouseButton_Left) && !orbit;
    if (!down) {
        if (groom_.doc.painting()) end_groom_stroke();
        groom_.picked = groom_.orbiting = false;
        return false;
    }
    if (!over_view && !groom_.doc.painting()) return false;
    // A drag that starts off the model orbits, as in ZBrush: no need to reach for Alt.
    if (groom_.orbiting) return false;
    if (!groom_.doc.painting() && !groom_.picked && groom_.surface && !groom_.hit && !groom_.panel.picking_from) {
        groom_.orbiting = true;
        return false;
    }
    if (!groom_.surface) return true;  // not yet: the surface is being made
    // "Pick the point" of a distance fill: this click is the point, not a stroke.
    if (groom_.panel.picking_from && !groom_.doc.painting()) {
        if (groom_.hit && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
            groom_.panel.fill_from = groom_.hit->position;
            groom_.panel.has_from = true;
            groom_.panel.picking_from = false;
            groom_.picked = true;
            test_event("groom fill point picked");
        }
        return true;
    }
    if (groom_.picked) return true;  // the picking click, held: no stroke
    if (!groom_.doc.painting()) {
        groom_.doc.begin(stroke_settings(groom_.panel, io.KeyCtrl), groom_targets());
        groom_.stroke_start = glfwGetTime();
    }
    if (groom_.hit) groom_.doc.add(*groom_.surface, groom_.hit->position);
    return true;
}

void Editor::end_groom_stroke() {
    if (!groom_.surface) return;
    std::optional<GroomEdit> edit = groom_.doc.end(*groom_.surface);
    // The stroke's maps uploaded whole, as a loaded file's are (its mipmaps made by
    // the GL): the look after a stroke is drawn exactly as after a save and reload.
    groom_.whole_upload = true;
    if (!edit) return;
    const uint64_t serial = history_.record_with_payload(params_, params_);
    size_t texels = 0;
    for (const MapPatch& p : edit->maps)
        texels += static_cast<size_t>(p.rect.x1 - p.rect.x0 + 1) * static_cast<size_t>(p.rect.y1 - p.rect.y0 + 1);
    char buf[160];
    std::snprintf(buf, sizeof buf, "groom stroke %s: %zu points, %zu texels in %zu maps; maps %016llx",
                  brush_name(edit->stroke.brush), edit->stroke.points.size(), texels, edit->maps.size(),
                  static_cast<unsigned long long>(groom_.doc.hash()));
    groom_.edits.emplace(serial, std::move(*edit));
    keep_groom_edits();
    test_event(buf);
}

// The strokes' texels, kept for undo, within kGroomUndoBytes: a stroke over a whole
// 1024 map keeps 8 MB (before and after), and the history holds 500 steps. The oldest
// go first; their steps then undo nothing, which the status line says once.
void Editor::keep_groom_edits() {
    constexpr size_t kGroomUndoBytes = size_t{512} << 20;
    size_t bytes = 0;
    for (auto it = groom_.edits.begin(); it != groom_.edits.end();) {
        if (!history_.holds(it->first)) {
            it = groom_.edits.erase(it);
            continue;
        }
        for (const MapPatch& p : it->second.maps) bytes += p.before.size() + p.after.size();
        ++it;
    }
    bool dropped = false;
    while (bytes > kGroomUndoBytes && groom_.edits.size() > 1) {
        for (const MapPatch& p : groom_.edits.begin()->second.maps) bytes -= p.before.size() + p.after.size();
        groom_.edits.erase(groom_.edits.begin());
        dropped = true;
    }
    if (dropped && !groom_.told_undo_limit) {
        groom_.told_undo_limit = true;
        say_warning("the oldest strokes can no longer be undone (their undo keeps 512 MB at most)", 10.0);
    }
}

// Undo and redo of strokes: the history says which, the document holds their texels.
void Editor::apply_groom_steps() {
    for (const EditHistory::Step& s : history_.take_steps()) {
        auto it = groom_.edits.find(s.serial);
        if (it == groom_.edits.end()) continue;  // a groom of another model, started over since
        groom_.doc.apply(it->second, s.undo);
        groom_.whole_upload = true;
        char buf[96];
        std::snprintf(buf, sizeof buf, "groom %s; maps %016llx", s.undo ? "undone" : "redone",
                      static_cast<unsigned long long>(groom_.doc.hash()));
        test_event(buf);
    }
}

void Editor::groom_key(int key) {
    if (key == GLFW_KEY_G) set_groom_mode(!groom_.on);
    if (!groom_.on) return;
    if (key == GLFW_KEY_LEFT_BRACKET) groom_.panel.radius = std::max(0.01f, groom_.panel.radius / 1.25f);
    if (key == GLFW_KEY_RIGHT_BRACKET) groom_.panel.radius = std::min(1.0f, groom_.panel.radius * 1.25f);
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_8) groom_.panel.brush = static_cast<Brush>(key - GLFW_KEY_1);
}

// The coats a length, density or colour stroke paints: all, or the one shown (the
// comb's map is the scene's: the document paints it once, whatever these are).
std::vector<int> Editor::groom_targets() const {
    std::vector<int> targets;
    if (groom_.panel.all_coats)
        for (int c = 0; c < coat_count(params_); ++c) targets.push_back(c);
    else targets.push_back(std::clamp(coats_.active, 0, coat_count(params_) - 1));
    return targets;
}

// The panel's groom section, while in the mode.
void Editor::draw_groom_section() {
    if (!groom_.on) return;
    switch (draw_groom_panel(groom_.panel, groom_.doc.strokes().size(), coat_count(params_) > 1)) {
    case GroomAction::copy_strokes: {
        ImGui::SetClipboardText(strokes_to_json(groom_.doc.strokes()).c_str());
        say("copied " + std::to_string(groom_.doc.strokes().size()) + " strokes (a strokes file for furlab groom)");
        test_event("groom strokes copied " + std::to_string(groom_.doc.strokes().size()));
        break;
    }
    case GroomAction::fill: {
        if (!groom_.surface) break;
        const Stroke fill = fill_settings(groom_.panel);
        groom_.doc.begin(fill, groom_targets());
        end_groom_fill(fill);
        break;
    }
    case GroomAction::leave: set_groom_mode(false); break;
    case GroomAction::none: break;
    }
}

void Editor::end_groom_fill(const Stroke& fill) {
    // A fill is one stroke of no points: the document applies it at its end.
    std::optional<GroomEdit> edit = groom_.doc.end(*groom_.surface);
    groom_.whole_upload = true;
    if (!edit) return;
    const uint64_t serial = history_.record_with_payload(params_, params_);
    groom_.edits.emplace(serial, std::move(*edit));
    keep_groom_edits();
    test_event("groom fill " + std::string(fill_name(fill.fill.kind)));
}

// The brush's circle on the surface under the cursor, in the view (ImGui's draw list).
void Editor::draw_brush_circle() {
    if (!groom_.on || !groom_.hit) return;
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec3 n = groom_.hit->normal, p = groom_.hit->position;
    const glm::vec3 u = glm::normalize(std::abs(n.y) < 0.9f ? glm::cross(n, glm::vec3(0, 1, 0)) : glm::cross(n, glm::vec3(1, 0, 0)));
    const glm::vec3 v = glm::cross(n, u);
    ImVec2 pts[48];
    int count = 0;
    for (int i = 0; i < 48; ++i) {
        const float t = 6.2831853f * static_cast<float>(i) / 48.0f;
        const glm::vec4 c = groom_.to_screen * glm::vec4(p + groom_.panel.radius * (std::cos(t) * u + std::sin(t) * v), 1.0f);
        if (!(c.w > 0)) return;
        pts[count++] = ImVec2((c.x / c.w * 0.5f + 0.5f) * io.DisplaySize.x, (0.5f - c.y / c.w * 0.5f) * io.DisplaySize.y);
    }
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const ImU32 col = groom_.doc.painting() ? IM_COL32(255, 140, 60, 255) : IM_COL32(255, 255, 255, 220);
    dl->AddPolyline(pts, count, IM_COL32(0, 0, 0, 140), ImDrawFlags_Closed, 3.5f);
    dl->AddPolyline(pts, count, col, ImDrawFlags_Closed, 1.5f);
    const glm::vec4 c = groom_.to_screen * glm::vec4(p, 1.0f);
    if (c.w > 0) {
        const ImVec2 centre((c.x / c.w * 0.5f + 0.5f) * io.DisplaySize.x, (0.5f - c.y / c.w * 0.5f) * io.DisplaySize.y);
        dl->AddCircleFilled(centre, 2.0f, col);
        if (opts_.test_events && told_.brush_shown != groom_.panel.radius) {
            told_.brush_shown = groom_.panel.radius;
            char buf[96];
            std::snprintf(buf, sizeof buf, "brush circle radius %.3f at %.0f %.0f", groom_.panel.radius, centre.x, centre.y);
            test_event(buf);
        }
    }
}

}  // namespace furlab::cli
