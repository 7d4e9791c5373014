// groom_document.hpp: the maps an artist paints in the editor, as one document beside
// the look: each coat's GroomMaps (the comb, shared by the coats, is coat 0's), the
// stroke being painted, and each finished stroke as an edit (the texels it changed,
// before and after) that undo and redo apply exactly, so an undo gives the maps back
// byte for byte. It keeps which texels changed since the editor last uploaded them,
// and the strokes done so far (what "Copy strokes" gives). GL-free and file-free:
// where a map comes from and goes to is the editor's (groom_files.hpp).
#pragma once

#include "groom/strokes.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace furlab {

// One map's change by a stroke: the texels of `rect`, row by row, before and after.
struct MapPatch {
    int coat = 0;
    GroomMap map = GroomMap::comb;
    TexelRect rect;
    bool created = false;  // the map was not there before: an undo takes it away again
    std::vector<uint8_t> before, after;
};

// A finished stroke, as undo and redo apply it.
struct GroomEdit {
    std::vector<MapPatch> maps;
    Stroke stroke;
};

// Texels of one map changed since the last take_damage().
struct MapDamage {
    int coat = 0;
    GroomMap map = GroomMap::comb;
    TexelRect rect;
    bool whole = false;  // the map came or went: upload (or drop) all of it
};

class GroomDocument {
public:
    // Forgets every map and stroke: another look, model or map size.
    void reset(int coats, int size);
    // A coat added (no maps yet) or the last ones taken away, keeping the rest: the
    // maps, the strokes and whether they are saved.
    void resize_coats(int coats);
    int coats() const { return static_cast<int>(maps_.size()); }
    int size() const { return size_; }
    GroomMaps& maps(int coat) { return maps_[static_cast<size_t>(coat)]; }
    const GroomMaps& maps(int coat) const { return maps_[static_cast<size_t>(coat)]; }
    const Image& map(int coat, GroomMap m) const { return maps(coat).of(m); }
    // Sets a map (read from its file to paint on; empty: none), as no edit.
    void set_map(int coat, GroomMap m, Image img);
    bool has(int coat, GroomMap m) const { return !map(coat, m).rgba.empty(); }

    // A stroke with `settings` on the coats `targets` (the comb's map is coat 0's,
    // whatever they are); its points come by add().
    void begin(const Stroke& settings, const std::vector<int>& targets);
    bool painting() const { return !painters_.empty(); }
    void add(const TexelSurface& surface, glm::vec3 point);
    // The stroke finished: its edit, or nothing when it changed no texel.
    std::optional<GroomEdit> end(const TexelSurface& surface);
    // Undo (`undo`) or redo an edit.
    void apply(const GroomEdit& edit, bool undo);

    // Changed since it was last asked, one entry per map.
    std::vector<MapDamage> take_damage();
    // Grows with every change of a texel (for redrawing and the autosave).
    uint64_t revision() const { return revision_; }
    // Unsaved strokes: changes since mark_saved().
    bool dirty() const { return dirty_; }
    void mark_saved() { dirty_ = false; }
    // FNV-1a over every map (whether it is there, then its bytes, coat by coat in the
    // order comb, length, density, colour): for tests to see maps come back exactly.
    uint64_t hash() const;
    // The strokes done, in order (undone ones taken off).
    const std::vector<Stroke>& strokes() const { return strokes_; }

private:
    struct Painter {
        int coat;
        StrokePainter painter;
        std::optional<Image> before;  // the target map as the stroke found it
        TexelRect changed;
    };
    void damage(int coat, GroomMap m, const TexelRect& r, bool whole = false);
    int size_ = 0;
    std::vector<GroomMaps> maps_;
    std::vector<Painter> painters_;
    GroomMap target_ = GroomMap::comb;
    std::vector<MapDamage> damage_;
    uint64_t revision_ = 0;
    bool dirty_ = false;
    std::vector<Stroke> strokes_;
};

}  // namespace furlab
