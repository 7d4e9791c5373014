// uv_layout.cpp: the UV layout picture of uv_layout.hpp: a half-space fill of each
// face at low opacity, then its edges as one-pixel lines (Bresenham). Lines are not
// anti-aliased on purpose: a paint program's fill tool stops at a hard edge.
#include "renderer/uv_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace furlab {

namespace {

constexpr uint8_t kFillAlpha = 56;  // about 22%: islands read, the paint under them shows
constexpr uint8_t kLine[4] = {235, 235, 235, 255};

struct Px {
    float x, y;
};

void blend_fill(Image& img, int x, int y) {
    uint8_t* p = img.at(x, y);
    if (p[3] >= kFillAlpha) return;  // overlapping faces do not add up to opaque
    p[0] = p[1] = p[2] = 200;
    p[3] = kFillAlpha;
}

void fill_triangle(Image& img, Px a, Px b, Px c) {
    const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) < 1e-12f) return;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(img.width - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(img.height - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
    const float s = area > 0 ? 1.0f : -1.0f;
    auto edge = [](Px p, Px q, float x, float y) { return (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x); };
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const float px = static_cast<float>(x) + 0.5f, py = static_cast<float>(y) + 0.5f;
            if (s * edge(a, b, px, py) >= 0 && s * edge(b, c, px, py) >= 0 && s * edge(c, a, px, py) >= 0)
                blend_fill(img, x, y);
        }
}

void draw_line(Image& img, Px a, Px b) {
    int x0 = static_cast<int>(std::floor(a.x)), y0 = static_cast<int>(std::floor(a.y));
    const int x1 = static_cast<int>(std::floor(b.x)), y1 = static_cast<int>(std::floor(b.y));
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    // A face far outside the picture (a broken UV of 1e6) must not spin here: the line
    // is clipped to a generous box first by giving up past its length.
    long long steps = static_cast<long long>(dx) - dy + 1;
    if (steps > 4ll * (img.width + img.height)) return;
    int err = dx + dy;
    for (; steps > 0; --steps) {
        if (x0 >= 0 && y0 >= 0 && x0 < img.width && y0 < img.height) std::copy(kLine, kLine + 4, img.at(x0, y0));
        if (x0 == x1 && y0 == y1) break;
        const int e2 = 2 * err;
        if (e2 >= dy) {
            err += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            err += dx;
            y0 += sy;
        }
    }
}

}  // namespace

void uv_layout_size(int map_width, int map_height, int& width, int& height) {
    width = map_width > 0 ? map_width : 2048;
    height = map_height > 0 ? map_height : 2048;
}

Image uv_layout_image(const Mesh& mesh, int width, int height) {
    Image img;
    img.width = std::clamp(width, 1, 8192);
    img.height = std::clamp(height, 1, 8192);
    img.rgba.assign(static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4, 0);
    const float w = static_cast<float>(img.width), h = static_cast<float>(img.height);
    // Face `i`'s corners in pixels, moved by whole tiles to the unit square as
    // GL_REPEAT draws it; false for a face with a non-finite UV.
    auto corners = [&](size_t i, Px p[3]) {
        glm::vec2 uv[3];
        for (int k = 0; k < 3; ++k) uv[k] = mesh.vertices[mesh.indices[i + static_cast<size_t>(k)]].uv;
        if (!std::isfinite(uv[0].x + uv[0].y + uv[1].x + uv[1].y + uv[2].x + uv[2].y)) return false;
        const glm::vec2 tile(std::floor(std::min({uv[0].x, uv[1].x, uv[2].x})),
                             std::floor(std::min({uv[0].y, uv[1].y, uv[2].y})));
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 q = uv[k] - tile;
            p[k] = {q.x * w, (1.0f - q.y) * h};  // t = 0 is the bottom row
        }
        return true;
    };
    Px p[3];
    // All the fills first, so that no face's fill covers a neighbour's outline.
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        if (corners(i, p)) fill_triangle(img, p[0], p[1], p[2]);
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        if (!corners(i, p)) continue;
        // An edge on the square's far side (s or t exactly 1) is drawn in its last pixel.
        for (Px& c : p) c = {std::min(c.x, w - 0.5f), std::min(c.y, h - 0.5f)};
        for (int k = 0; k < 3; ++k) draw_line(img, p[k], p[(k + 1) % 3]);
    }
    return img;
}

}  // namespace furlab
