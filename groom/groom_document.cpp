// groom_document.cpp: the painted maps, their strokes and their undo (see header).
#include "groom/groom_document.hpp"

#include <algorithm>
#include <utility>

namespace furlab {

namespace {
// The texels of `r` in `img`, row by row.
std::vector<uint8_t> copy_rect(const Image& img, const TexelRect& r) {
    std::vector<uint8_t> out;
    const size_t row = static_cast<size_t>(r.x1 - r.x0 + 1) * 4;
    out.reserve(row * static_cast<size_t>(r.y1 - r.y0 + 1));
    for (int y = r.y0; y <= r.y1; ++y) out.insert(out.end(), img.at(r.x0, y), img.at(r.x0, y) + row);
    return out;
}

void paste_rect(Image& img, const TexelRect& r, const std::vector<uint8_t>& texels) {
    const size_t row = static_cast<size_t>(r.x1 - r.x0 + 1) * 4;
    for (int y = r.y0; y <= r.y1; ++y)
        std::copy_n(texels.begin() + static_cast<long>(row * static_cast<size_t>(y - r.y0)), row, img.at(r.x0, y));
}
}  // namespace

void GroomDocument::reset(int coats, int size) {
    size_ = size;
    maps_.assign(static_cast<size_t>(std::max(coats, 1)), GroomMaps{});
    for (GroomMaps& m : maps_) m.size = size;
    painters_.clear();
    damage_.clear();
    strokes_.clear();
    dirty_ = false;
    ++revision_;
}

void GroomDocument::resize_coats(int coats) {
    const size_t n = static_cast<size_t>(std::max(coats, 1));
    if (n == maps_.size()) return;
    maps_.resize(n, GroomMaps{});
    for (GroomMaps& m : maps_) m.size = size_;
    ++revision_;
}

void GroomDocument::set_map(int coat, GroomMap m, Image img) {
    maps(coat).of(m) = std::move(img);
    damage(coat, m, {}, true);
}

void GroomDocument::begin(const Stroke& settings, const std::vector<int>& targets) {
    painters_.clear();
    target_ = settings.target();
    // The comb's map is the scene's, kept as coat 0's: painted once whatever the targets.
    const std::vector<int> coats = target_ == GroomMap::comb ? std::vector<int>{0} : targets;
    for (int c : coats) {
        if (c < 0 || c >= this->coats()) continue;
        painters_.push_back({c, StrokePainter(settings), has(c, target_) ? std::optional(map(c, target_)) : std::nullopt, {}});
    }
}

void GroomDocument::add(const TexelSurface& surface, glm::vec3 point) {
    for (Painter& p : painters_) {
        const bool had = has(p.coat, target_);
        const TexelRect r = p.painter.add(maps(p.coat), surface, point);
        p.changed.add(r);
        damage(p.coat, target_, r, !had && has(p.coat, target_));
    }
}

std::optional<GroomEdit> GroomDocument::end(const TexelSurface& surface) {
    GroomEdit edit;
    for (Painter& p : painters_) {
        const bool had = has(p.coat, target_);
        const TexelRect r = p.painter.finish(maps(p.coat), surface);
        p.changed.add(r);
        damage(p.coat, target_, r, !had && has(p.coat, target_));
        if (edit.maps.empty()) edit.stroke = p.painter.stroke();
        if (p.changed.empty()) continue;
        MapPatch patch;
        patch.coat = p.coat;
        patch.map = target_;
        patch.rect = p.changed;
        patch.created = !p.before;
        if (p.before) patch.before = copy_rect(*p.before, p.changed);
        patch.after = copy_rect(map(p.coat, target_), p.changed);
        edit.maps.push_back(std::move(patch));
    }
    if (!painters_.empty() && edit.maps.empty()) edit.stroke = painters_.front().painter.stroke();
    const int only = painters_.size() == 1 ? painters_.front().coat : -1;
    painters_.clear();
    if (edit.maps.empty()) return std::nullopt;
    // One coat of several painted: the stroke says which; all of them: none.
    edit.stroke.coat = target_ == GroomMap::comb || coats() == 1 ? -1 : only;
    strokes_.push_back(edit.stroke);
    dirty_ = true;
    return edit;
}

void GroomDocument::apply(const GroomEdit& edit, bool undo) {
    for (const MapPatch& p : edit.maps) {
        // An edit of maps of another size (the document started over since) is no edit.
        if (p.coat >= coats() || p.rect.x1 >= size_ || p.rect.y1 >= size_) continue;
        Image& img = maps(p.coat).of(p.map);
        if (undo && p.created) {
            img = Image{};
            damage(p.coat, p.map, {}, true);
            continue;
        }
        const bool had = !img.rgba.empty();
        if (!had) ensure_map(maps(p.coat), p.map);
        paste_rect(img, p.rect, undo ? p.before : p.after);
        damage(p.coat, p.map, p.rect, !had);
    }
    if (undo && !strokes_.empty()) strokes_.pop_back();
    if (!undo) strokes_.push_back(edit.stroke);
    dirty_ = true;
}

void GroomDocument::damage(int coat, GroomMap m, const TexelRect& r, bool whole) {
    if (r.empty() && !whole) return;
    ++revision_;
    for (MapDamage& d : damage_)
        if (d.coat == coat && d.map == m) {
            d.rect.add(r);
            d.whole |= whole;
            return;
        }
    damage_.push_back({coat, m, r, whole});
}

uint64_t GroomDocument::hash() const {
    uint64_t h = 1469598103934665603ull;
    for (int c = 0; c < coats(); ++c)
        for (GroomMap m : {GroomMap::comb, GroomMap::length, GroomMap::density, GroomMap::color}) {
            h = (h ^ static_cast<uint64_t>(has(c, m))) * 1099511628211ull;
            for (uint8_t b : map(c, m).rgba) h = (h ^ b) * 1099511628211ull;
        }
    return h;
}

std::vector<MapDamage> GroomDocument::take_damage() { return std::exchange(damage_, {}); }

}  // namespace furlab
