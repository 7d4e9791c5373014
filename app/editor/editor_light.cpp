// editor_light.cpp: placing the light in the viewport. Ctrl+drag over the view puts
// the light where the cursor points: the model's outline, as seen, is a trackball,
// and the light comes from the point of it under the cursor (from the camera at its
// middle, from the side at its rim), so the highlight lands where the artist points.
// While dragging, the outline and an arrow from the light into the model are drawn
// over the view (ImGui's draw list: no GL here). One drag is one undoable edit. With
// "Light follows camera" the direction is kept in the view's space, so it stays put
// on screen while the camera orbits. Not the lighting itself (the shaders).
#include "app/editor/editor.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace furlab::cli {

std::optional<ModelOutline> Editor::model_outline(float reach) const {
    const ImGuiIO& io = ImGui::GetIO();
    const float w = io.DisplaySize.x, h = io.DisplaySize.y;
    if (w < 1 || h < 1) return std::nullopt;
    const Renderer::Sphere s = renderer_->model_sphere(params_);
    const glm::vec3 centre(view_.model * glm::vec4(s.center, 1.0f));
    const glm::vec4 clip = view_.camera.projection(w / h) * view_.camera.view() * glm::vec4(centre, 1.0f);
    if (!(clip.w > 0)) return std::nullopt;  // the model behind the camera
    const float d = std::max(1e-3f, glm::length(view_.camera.eye() - centre));
    return ModelOutline{(clip.x / clip.w * 0.5f + 0.5f) * w, (0.5f - clip.y / clip.w * 0.5f) * h,
                   (s.radius + reach) / (d * std::tan(view_.camera.fov_y * 0.5f)) * h * 0.5f};
}

void Editor::place_light(float mouse_x, float mouse_y) {
    if (!view_.light_from) view_.light_from = params_;
    const std::optional<ModelOutline> o = model_outline(fur_reach(params_));
    if (!o) return;  // nothing to point at
    const float cx = o->cx, cy = o->cy, r = o->radius;
    const glm::mat4 view = view_.camera.view();
    glm::vec2 uv((mouse_x - cx) / r, (cy - mouse_y) / r);
    if (glm::length(uv) > 1.0f) uv = glm::normalize(uv);
    const glm::vec3 in_view(uv.x, uv.y, std::sqrt(std::max(0.0f, 1.0f - glm::dot(uv, uv))));
    params_.scene.light_dir = params_.scene.light_follows_camera ? in_view : glm::transpose(glm::mat3(view)) * in_view;
    view_.light_handle = {true, cx, cy, r, mouse_x, mouse_y};
}

void Editor::finish_light_drag() {
    if (!view_.light_from) return;
    history_.record(*view_.light_from, params_);
    view_.light_from.reset();
    view_.light_handle.shown = false;
    test_event("light moved to " + format_value(*find_field("light_dir"), params_));
}

// The outline the light moves on, a sun at the cursor and an arrow from it into the
// model: what the light does, while the drag lasts.
void Editor::draw_light_handle() {
    const auto& l = view_.light_handle;
    if (!l.shown) return;
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const ImU32 sun = IM_COL32(255, 214, 92, 255), faint = IM_COL32(255, 214, 92, 90);
    dl->AddCircle(ImVec2(l.cx, l.cy), l.radius, faint, 64, 1.5f);
    const ImVec2 from(l.mouse_x, l.mouse_y);
    dl->AddCircleFilled(from, 7.0f, sun);
    const glm::vec2 to_centre(l.cx - l.mouse_x, l.cy - l.mouse_y);
    const float len = glm::length(to_centre);
    if (len > 16.0f) {
        const glm::vec2 dir = to_centre / len, tip = glm::vec2(from.x, from.y) + dir * std::min(len * 0.6f, l.radius);
        const glm::vec2 side(-dir.y, dir.x);
        dl->AddLine(from, ImVec2(tip.x, tip.y), sun, 2.5f);
        const glm::vec2 a = tip - dir * 12.0f + side * 6.0f, b = tip - dir * 12.0f - side * 6.0f;
        dl->AddTriangleFilled(ImVec2(tip.x, tip.y), ImVec2(a.x, a.y), ImVec2(b.x, b.y), sun);
    }
    dl->AddText(ImVec2(from.x + 10.0f, from.y - 18.0f), sun, "light");
}

}  // namespace furlab::cli
