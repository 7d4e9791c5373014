// editor_groom_maps.cpp: the Groom mode's painted maps beside the look
// (groom/groom_document.hpp): read from the files the look names (again when a paint
// program saves one), the surface the brush paints on made off the frame loop, drawn
// through the asset cache under "groom:COAT:MAP" keys with only the texels a frame's
// dabs changed uploaded, saved as PNGs beside the preset and autosaved beside the
// autosave. Not here: painting and undo (editor_groom.cpp).
#include "app/editor/editor.hpp"

#include "groom/groom_files.hpp"
#include "io/printable.hpp"

#include <cstdio>

namespace furlab::cli {

namespace {
std::string painted_key(int coat, GroomMap m) { return "groom:" + std::to_string(coat) + ":" + groom_map_name(m); }
}  // namespace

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
    groom_.doc.resize_coats(coats);  // a coat added or taken away: its maps with it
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
    // Nothing painted or read yet: new maps are the look's groom_map_size a side.
    bool any = false;
    for (int c = 0; c < groom_.doc.coats(); ++c)
        for (GroomMap m : kGroomMaps) any |= groom_.doc.has(c, m);
    if (groom_.size == 0 || !any) groom_.size = params_.scene.groom_map_size;
    if (groom_.doc.size() != groom_.size) {  // the strokes kept for undo were of the old size
        groom_.doc.reset(coats, groom_.size);
        groom_.edits.clear();
    }
    if (groom_.surface && groom_.surface->size() != groom_.size) groom_.surface.reset();
    if (!groom_.on) return;
    // The surface: 150 ms for the sphere at 1024, seconds for a large mesh. One made
    // for another model or size (changed while it was being made) is let go.
    if (!groom_.surface && !groom_.surface_job.valid()) {
        groom_.panel.note = "preparing the surface for the brush...";
        groom_.surface_for = model + "|" + std::to_string(groom_.size);
        groom_.surface_job = std::async(std::launch::async, [mesh = renderer_->cpu_mesh_for(params_), size = groom_.size] {
            return std::make_shared<const TexelSurface>(mesh, size);
        });
    }
    if (groom_.surface_job.valid() &&
        groom_.surface_job.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        std::shared_ptr<const TexelSurface> made = groom_.surface_job.get();
        if (groom_.surface_for != model + "|" + std::to_string(groom_.size)) return;  // the next frame starts anew
        groom_.surface = std::move(made);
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
                      static_cast<unsigned long long>(groom_.doc.hash()));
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
