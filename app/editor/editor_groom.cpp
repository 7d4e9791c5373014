// editor_groom.cpp: the Groom mode (G, or the panel's "Groom" button). The left mouse
// paints on the model with the brush of the panel's groom section; Alt+drag and the
// middle button still orbit. The brush is a circle on the surface under the cursor
// (a ray against the mesh, geometry/mesh_pick.hpp), its radius in model units ([ and
// ]). The painted maps are a document beside the look (groom/groom_document.hpp):
// drawn through the asset cache under "groom:COAT:MAP" keys, taking only the texels a
// frame's dabs changed; one undo step a stroke, in the settings' history; saved as
// PNGs beside the preset, autosaved beside the autosave. Not here: the brushes
// (groom/), the panel's widgets (ui/groom_panel.cpp).
#include "app/editor/editor.hpp"

#include "geometry/mesh_pick.hpp"
#include "groom/groom_files.hpp"
#include "io/printable.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <imgui.h>

#include <cstdio>

namespace furlab::cli {

namespace {
std::string painted_key(int coat, GroomMap m) { return "groom:" + std::to_string(coat) + ":" + groom_map_name(m); }

// FNV-1a over every map, for tests to see that an undo gives the maps back exactly.
uint64_t maps_hash(const GroomDocument& doc) {
    uint64_t h = 1469598103934665603ull;
    for (int c = 0; c < doc.coats(); ++c)
        for (GroomMap m : kGroomMaps) {
            h = (h ^ static_cast<uint64_t>(doc.has(c, m))) * 1099511628211ull;
            for (uint8_t b : doc.map(c, m).rgba) h = (h ^ b) * 1099511628211ull;
        }
    return h;
}
}  // namespace

void Editor::set_groom_mode(bool on) {
    if (groom_.on == on) return;
    if (!on && groom_.doc.painting()) end_groom_stroke();
    groom_.on = on;
    test_event(on ? "groom mode on" : "groom mode off");
    if (on) say("Groom: drag on the model to paint; Alt+drag or the middle button orbits; G leaves", {}, 6.0);
    if (on && opts_.test_events) {  // where the model is on screen, for tests to paint on
        const ImGuiIO& io = ImGui::GetIO();
        const float w = io.DisplaySize.x, h = io.DisplaySize.y;
        const Renderer::Sphere s = renderer_->model_sphere(params_);
        const glm::vec3 centre(view_.model * glm::vec4(s.center, 1.0f));
        const glm::vec4 clip = view_.camera.projection(w / h) * view_.camera.view() * glm::vec4(centre, 1.0f);
        const float d = std::max(1e-3f, glm::length(view_.camera.eye() - centre));
        char buf[96];
        std::snprintf(buf, sizeof buf, "groom model at %.0f %.0f radius %.0f", (clip.x / clip.w * 0.5f + 0.5f) * w,
                      (0.5f - clip.y / clip.w * 0.5f) * h, s.radius / (d * std::tan(view_.camera.fov_y * 0.5f)) * h * 0.5f);
        test_event(buf);
    }
}

// The document and the surface follow the look's model and map size: another model
// (or size) starts a new groom, on a surface made off the frame loop.
void Editor::sync_groom() {
    const std::string model = model_key(params_);
    const bool loading = !look_model_loading().empty();
    const int coats = coat_count(params_);
    if (!groom_.on && groom_.doc.coats() == 0) return;  // nothing painted, not grooming
    if (loading) return;
    if (model != groom_.model) {
        groom_.model = model;
        groom_.surface.reset();
        groom_.size = 0;
        groom_.doc.reset(coats, 0);
        groom_.edits.clear();
        for (auto& per_coat : groom_.sources) per_coat.fill(std::string());
        groom_.known.clear();
    }
    if (groom_.doc.coats() != coats) {  // a coat added or taken away: its maps with it
        GroomDocument grown;
        grown.reset(coats, groom_.doc.size());
        for (int c = 0; c < std::min(coats, groom_.doc.coats()); ++c)
            for (GroomMap m : kGroomMaps)
                if (groom_.doc.has(c, m)) grown.set_map(c, m, groom_.doc.map(c, m));
        groom_.doc = std::move(grown);
    }
    // The maps the look names, read to paint on: a file new to this map (a preset, the
    // map browser) is read again; one the groom wrote or read before is not.
    for (int c = 0; c < coats && c < 4; ++c)
        for (GroomMap m : kGroomMaps) {
            if (m == GroomMap::comb && c > 0) continue;
            const std::string& path = groom_map_field(params_, m, c);
            std::string& source = groom_.sources[static_cast<size_t>(c)][static_cast<size_t>(m)];
            if (path.empty() || path == source || groom_.known.count(painted_key(c, m) + "|" + path)) continue;
            source = path;
            groom_.known.insert(painted_key(c, m) + "|" + path);
            int size = groom_.size;
            Image img;
            std::string e;
            if (!load_groom_map(path, size, img, e)) {
                say_warning("not painting on " + file_name_of(path) + ": " + e, 10.0);
                err_ << "furlab: warning: " << printable(e) << "\n";
                continue;
            }
            groom_.size = size;
            if (groom_.doc.size() != size) groom_.doc.reset(coats, size);
            groom_.doc.set_map(c, m, std::move(img));
            std::error_code ec;
            groom_.source_times[static_cast<size_t>(c)][static_cast<size_t>(m)] = std::filesystem::last_write_time(path, ec);
        }
    if (groom_.size == 0) groom_.size = params_.scene.groom_map_size;
    if (groom_.doc.size() != groom_.size) groom_.doc.reset(coats, groom_.size);
    if (!groom_.on) return;
    // The surface: 150 ms for the sphere at 1024, seconds for a large mesh.
    if (!groom_.surface && !groom_.surface_job.valid()) {
        groom_.panel.note = "preparing the surface for the brush...";
        groom_.surface_job = std::async(std::launch::async, [mesh = renderer_->cpu_mesh_for(params_), size = groom_.size] {
            return std::make_shared<const TexelSurface>(mesh, size);
        });
    }
    if (groom_.surface_job.valid() &&
        groom_.surface_job.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        groom_.surface = groom_.surface_job.get();
        groom_.panel.note.clear();
        if (groom_.surface->overlapping() > 0) {
            char buf[200];
            std::snprintf(buf, sizeof buf,
                          "%d texels are covered twice (overlapping or mirrored UVs): a stroke there paints two places",
                          groom_.surface->overlapping());
            groom_.panel.note = buf;
            say_warning(buf, 8.0);
        }
        char ready[64];
        std::snprintf(ready, sizeof ready, "groom surface ready; maps %016llx",
                      static_cast<unsigned long long>(maps_hash(groom_.doc)));
        test_event(ready);
    }
}

// A map painted on, saved since by another program: read again, and painting goes
// on from it (unless strokes here are unsaved: they are kept, and the artist told).
void Editor::reload_groom_sources() {
    for (int c = 0; c < groom_.doc.coats() && c < 4; ++c)
        for (GroomMap m : kGroomMaps) {
            const std::string& path = groom_.sources[static_cast<size_t>(c)][static_cast<size_t>(m)];
            auto& when = groom_.source_times[static_cast<size_t>(c)][static_cast<size_t>(m)];
            std::error_code ec;
            const auto now = path.empty() ? when : std::filesystem::last_write_time(path, ec);
            if (path.empty() || ec || now == when) continue;
            when = now;
            if (groom_.doc.dirty()) {
                say_warning(file_name_of(path) + " changed on disk; your unsaved strokes are kept (saving writes over it)");
                continue;
            }
            int size = groom_.size;
            Image img;
            std::string e;
            if (!load_groom_map(path, size, img, e)) continue;  // the preview's note says why
            groom_.doc.set_map(c, m, std::move(img));
            test_event("groom map reloaded " + path);
        }
}

// Where the cursor's ray meets the model, in the model's own space (the maps').
void Editor::update_groom_hit(float mouse_x, float mouse_y) {
    groom_.hit.reset();
    const ImGuiIO& io = ImGui::GetIO();
    const float w = io.DisplaySize.x, h = io.DisplaySize.y;
    if (w < 1 || h < 1 || !groom_.surface) return;
    const glm::mat4 model = view_.model * renderer_->orientation(params_);
    groom_.to_screen = view_.camera.projection(w / h) * view_.camera.view() * model;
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
    else groom_.hit.reset();
    const bool orbit = io.KeyAlt || io.KeyShift;
    const bool down = ImGui::IsMouseDown(ImGuiMouseButton_Left) && !orbit;
    if (!down) {
        if (groom_.doc.painting()) end_groom_stroke();
        groom_.picked = false;
        return false;
    }
    if (!over_view && !groom_.doc.painting()) return false;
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
        Stroke settings = stroke_settings(groom_.panel, io.KeyCtrl);
        std::vector<int> targets;
        const GroomMap target = settings.target();
        if (target == GroomMap::comb || groom_.panel.all_coats)
            for (int c = 0; c < coat_count(params_); ++c) targets.push_back(c);
        else targets.push_back(std::clamp(coats_.active, 0, coat_count(params_) - 1));
        groom_.doc.begin(settings, targets);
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
                  static_cast<unsigned long long>(maps_hash(groom_.doc)));
    groom_.edits.emplace(serial, std::move(*edit));
    for (auto it = groom_.edits.begin(); it != groom_.edits.end();)
        it = history_.holds(it->first) ? std::next(it) : groom_.edits.erase(it);
    test_event(buf);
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
                      static_cast<unsigned long long>(maps_hash(groom_.doc)));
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
        Stroke fill = fill_settings(groom_.panel);
        std::vector<int> targets;
        if (groom_.panel.all_coats)
            for (int c = 0; c < coat_count(params_); ++c) targets.push_back(c);
        else targets.push_back(std::clamp(coats_.active, 0, coat_count(params_) - 1));
        groom_.doc.begin(fill, targets);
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
    (void)fill;
    groom_.whole_upload = true;
    if (!edit) return;
    const uint64_t serial = history_.record_with_payload(params_, params_);
    groom_.edits.emplace(serial, std::move(*edit));
    test_event("groom fill " + std::string(fill_name(fill.fill.kind)));
}

// The look as drawn: each painted map under its key in the cache, the frame's
// changes uploaded as only their texels.
Look Editor::groom_look(const Look& look) {
    if (groom_.doc.coats() == 0) return look;
    const bool whole = std::exchange(groom_.whole_upload, false);
    std::vector<MapDamage> damage = groom_.doc.take_damage();
    for (int c = 0; c < groom_.doc.coats(); ++c)
        for (GroomMap m : kGroomMaps) {
            const std::string key = painted_key(c, m);
            if (!groom_.doc.has(c, m)) {
                assets_.drop_map(key);
                continue;
            }
            const MapDamage* d = nullptr;
            for (const MapDamage& x : damage)
                if (x.coat == c && x.map == m) d = &x;
            if (whole || (d && d->whole) || !assets_.map(key, groom_.scratch)) {
                assets_.put_map(key, groom_.doc.map(c, m));
            } else if (d && !d->rect.empty()) {
                const AssetCache::PaintRect r{d->rect.x0, d->rect.y0, d->rect.x1, d->rect.y1};
                assets_.put_map(key, groom_.doc.map(c, m), &r);
            }
        }
    return painted_look(look);
}

Look Editor::painted_look(const Look& look) const {
    if (groom_.doc.coats() == 0 || coat_count(look) != groom_.doc.coats()) return look;
    Look out = look;
    for (int c = 0; c < groom_.doc.coats(); ++c)
        for (GroomMap m : kGroomMaps)
            if (groom_.doc.has(c, m) && (m != GroomMap::comb || c == 0)) groom_map_field(out, m, c) = painted_key(c, m);
    return out;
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

// Save: every painted map beside the preset, its field naming the file.
bool Editor::save_groom_maps(const std::string& preset_path, std::string& error) {
    if (groom_.doc.coats() == 0) return true;
    const std::filesystem::path target(preset_path);
    const std::string stem = (target.parent_path() / target.stem()).string();
    for (int c = 0; c < groom_.doc.coats(); ++c)
        for (GroomMap m : kGroomMaps) {
            if (!groom_.doc.has(c, m) || (m == GroomMap::comb && c > 0)) continue;
            const std::string file = std::filesystem::absolute(groom_map_file(stem, m, c)).string();
            if (!write_png(file, groom_.doc.map(c, m), error)) return false;
            groom_map_field(params_, m, c) = file;
            groom_.sources[static_cast<size_t>(c)][static_cast<size_t>(m)] = file;
            groom_.known.insert(painted_key(c, m) + "|" + file);
        }
    panel_.committed = params_;
    groom_.doc.mark_saved();
    return true;
}

// The autosave's look: the painted maps written beside it (autosave.comb.png, ...).
bool Editor::autosave_groom_maps(Look& look, const std::filesystem::path& autosave, std::string& error) {
    if (!groom_.doc.dirty()) return true;
    const std::string stem = (autosave.parent_path() / autosave.stem()).string();
    for (int c = 0; c < groom_.doc.coats() && c < coat_count(look); ++c)
        for (GroomMap m : kGroomMaps) {
            if (!groom_.doc.has(c, m) || (m == GroomMap::comb && c > 0)) continue;
            const std::string file = groom_map_file(stem, m, c);
            if (!write_png(file, groom_.doc.map(c, m), error)) return false;
            groom_map_field(look, m, c) = file;
            // A restored look paints on these files: its own write is no change by another program.
            if (groom_.sources[static_cast<size_t>(c)][static_cast<size_t>(m)] == file) {
                std::error_code ec;
                groom_.source_times[static_cast<size_t>(c)][static_cast<size_t>(m)] = std::filesystem::last_write_time(file, ec);
            }
        }
    return true;
}

}  // namespace furlab::cli
