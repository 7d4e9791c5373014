// brush.cpp: the brushes (see header).
#include "groom/brush.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace furlab {
namespace {

constexpr struct {
    Brush brush;
    const char* name;
} kBrushes[] = {{Brush::comb, "comb"},   {Brush::length, "length"}, {Brush::cut, "cut"},
                {Brush::density, "density"}, {Brush::color, "color"}, {Brush::puff, "puff"},
                {Brush::smooth, "smooth"}, {Brush::erase, "erase"}};

uint8_t to_byte(float v) { return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

// The flow a comb texel holds, -1..1 each (128 is 0, as comb.glsl reads it).
glm::vec2 flow_of(const uint8_t* t) { return glm::vec2((t[0] - 128.0f) / 127.0f, (t[1] - 128.0f) / 127.0f); }
void set_flow(uint8_t* t, glm::vec2 f) {
    t[0] = to_byte(128.0f + 127.0f * std::clamp(f.x, -1.0f, 1.0f));
    t[1] = to_byte(128.0f + 127.0f * std::clamp(f.y, -1.0f, 1.0f));
}

// How much a length or density dab adds at full weight, of 255: a few dabs of a stroke
// make a clear change, and a stroke's overlapping dabs do not saturate at once.
constexpr float kGrowStep = 24.0f;

}  // namespace

bool brush_from_name(std::string_view name, Brush& out) {
    for (const auto& b : kBrushes)
        if (name == b.name) {
            out = b.brush;
            return true;
        }
    return false;
}

const char* brush_name(Brush brush) {
    for (const auto& b : kBrushes)
        if (b.brush == brush) return b.name;
    return "?";
}

const char* groom_map_name(GroomMap m) {
    switch (m) {
    case GroomMap::comb: return "comb";
    case GroomMap::length: return "length";
    case GroomMap::density: return "density";
    case GroomMap::color: return "color";
    }
    return "?";
}

GroomMap map_of(Brush b, GroomMap active) {
    switch (b) {
    case Brush::comb:
    case Brush::puff: return GroomMap::comb;
    case Brush::length:
    case Brush::cut: return GroomMap::length;
    case Brush::density: return GroomMap::density;
    case Brush::color: return GroomMap::color;
    case Brush::smooth:
    case Brush::erase: return active;
    }
    return active;
}

Image& GroomMaps::of(GroomMap m) {
    switch (m) {
    case GroomMap::comb: return comb;
    case GroomMap::length: return length;
    case GroomMap::density: return density;
    case GroomMap::color: return color;
    }
    return comb;
}
const Image& GroomMaps::of(GroomMap m) const { return const_cast<GroomMaps*>(this)->of(m); }

void neutral_texel(GroomMap m, uint8_t out[4]) {
    const uint8_t v = m == GroomMap::comb ? 128 : 255;
    out[0] = out[1] = out[2] = v;
    out[3] = 255;
}

void ensure_map(GroomMaps& maps, GroomMap m) {
    Image& img = maps.of(m);
    if (img.width == maps.size && img.height == maps.size && !img.rgba.empty()) return;
    img.width = img.height = maps.size;
    img.rgba.resize(static_cast<size_t>(maps.size) * maps.size * 4);
    uint8_t t[4];
    neutral_texel(m, t);
    for (size_t i = 0; i < img.rgba.size(); i += 4) std::copy(t, t + 4, img.rgba.begin() + static_cast<long>(i));
}

void TexelRect::add(int x, int y) {
    if (empty()) {
        x0 = x1 = x;
        y0 = y1 = y;
        return;
    }
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
}

void TexelRect::add(const TexelRect& r) {
    if (r.empty()) return;
    add(r.x0, r.y0);
    add(r.x1, r.y1);
}

float dab_weight(float d, float radius, float strength, float falloff) {
    if (!(radius > 0.0f) || d >= radius) return 0.0f;
    const float f = std::clamp(falloff, 0.0f, 1.0f), inner = 1.0f - f, x = d / radius;
    if (x <= inner) return std::clamp(strength, 0.0f, 1.0f);
    const float u = (x - inner) / f, q = 1.0f - u * u;
    return std::clamp(strength, 0.0f, 1.0f) * q * q;
}

TexelRect apply_dab(GroomMaps& maps, const TexelSurface& surface, const Dab& dab) {
    TexelRect changed;
    if (maps.size != surface.size()) return changed;
    const GroomMap target = map_of(dab.brush, dab.active);
    ensure_map(maps, target);
    Image& img = maps.of(target);
    // Smooth reads the map as it was before the dab, not as it is being changed: its
    // new texels are gathered first and written after (not a copy of the whole map).
    struct Smoothed {
        int x, y;
        uint8_t rgb[3];
    };
    std::vector<Smoothed> smoothed;
    uint8_t neutral[4];
    neutral_texel(target, neutral);
    surface.for_each_within(dab.center, dab.radius, [&](int x, int y, const TexelPoint& p, float d) {
        const float w = dab_weight(d, dab.radius, dab.strength, dab.falloff);
        if (w <= 0.0f) return;
        uint8_t* t = img.at(x, y);
        uint8_t old[4] = {t[0], t[1], t[2], t[3]};
        switch (dab.brush) {
        case Brush::comb: {
            // The stroke's way in this texel's own frame, so a comb across a seam is one
            // direction on the model whatever each island's UVs do.
            const glm::vec3 along = dab.direction - p.normal * glm::dot(p.normal, dab.direction);
            glm::vec2 f(glm::dot(along, p.tangent), glm::dot(along, p.bitangent));
            const float len = glm::length(f);
            if (len < 1e-6f) return;
            set_flow(t, glm::mix(flow_of(t), f / len, w));
            break;
        }
        case Brush::puff: set_flow(t, flow_of(t) * (1.0f - w)); break;
        case Brush::length:
        case Brush::density: t[0] = t[1] = t[2] = to_byte(t[0] + (dab.invert ? -1.0f : 1.0f) * kGrowStep * w); break;
        case Brush::cut: t[0] = t[1] = t[2] = to_byte(t[0] + (255.0f * std::clamp(dab.value, 0.0f, 1.0f) - t[0]) * w); break;
        case Brush::color:
            for (int c = 0; c < 3; ++c) t[c] = to_byte(t[c] + (255.0f * std::clamp(dab.color[c], 0.0f, 1.0f) - t[c]) * w);
            break;
        case Brush::smooth: {
            const int n = maps.size;
            Smoothed out{x, y, {}};
            for (int c = 0; c < 3; ++c) {
                float sum = 0.0f;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) sum += img.at((x + dx + n) % n, (y + dy + n) % n)[c];
                out.rgb[c] = to_byte(t[c] + (sum / 9.0f - t[c]) * w);
            }
            smoothed.push_back(out);
            return;
        }
        case Brush::erase:
            for (int c = 0; c < 3; ++c) t[c] = to_byte(t[c] + (neutral[c] - t[c]) * w);
            break;
        }
        if (t[0] != old[0] || t[1] != old[1] || t[2] != old[2]) changed.add(x, y);
    });
    for (const Smoothed& s : smoothed) {
        uint8_t* t = img.at(s.x, s.y);
        if (t[0] == s.rgb[0] && t[1] == s.rgb[1] && t[2] == s.rgb[2]) continue;
        std::copy(s.rgb, s.rgb + 3, t);
        changed.add(s.x, s.y);
    }
    return changed;
}

}  // namespace furlab
