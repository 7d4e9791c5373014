// screen_rect.cpp: see screen_rect.hpp.
#include "renderer/screen_rect.hpp"

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace furlab {

namespace {

// The pixels whose area the span [min, max] (in pixels) touches, plus one of
// rasterisation and filter slack on each side, clipped to the target.
PixelRect covering(float min_x, float min_y, float max_x, float max_y, int width, int height) {
    const int x0 = std::max(static_cast<int>(std::floor(min_x)) - 1, 0);
    const int y0 = std::max(static_cast<int>(std::floor(min_y)) - 1, 0);
    const int x1 = std::min(static_cast<int>(std::ceil(max_x)) + 1, width);
    const int y1 = std::min(static_cast<int>(std::ceil(max_y)) + 1, height);
    if (x1 <= x0 || y1 <= y0) return {};
    return {x0, y0, x1 - x0, y1 - y0};
}

// The interval of tan(angle off the view axis) a circle of `radius` at lateral offset
// `lateral` and depth `depth` covers, seen from the origin; false if the lines that
// touch it leave the half-space in front of the eye.
bool tangent_span(float lateral, float depth, float radius, float& lo, float& hi) {
    const float dist = std::sqrt(lateral * lateral + depth * depth);
    if (depth <= 0.0f || dist <= radius) return false;
    const float center = std::atan2(lateral, depth), half = std::asin(radius / dist);
    constexpr float kLimit = 1.5607963f;  // pi/2 - 0.01: tan is unbounded beyond
    if (center - half <= -kLimit || center + half >= kLimit) return false;
    lo = std::tan(center - half);
    hi = std::tan(center + half);
    return true;
}

}  // namespace

PixelRect PixelRect::grown(int dx, int dy, int w, int h) const {
    if (empty()) return *this;
    int x0 = std::max(0, x - dx), y0 = std::max(0, y - dy);
    int x1 = std::min(w, x + width + dx), y1 = std::min(h, y + height + dy);
    return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

PixelRect projected_box(const glm::vec3& lo, const glm::vec3& hi, const glm::mat4& clip_from_box, int width,
                        int height) {
    const PixelRect whole{0, 0, width, height};
    float min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 corner((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
        glm::vec4 c = clip_from_box * glm::vec4(corner, 1.0f);
        // At or behind the eye plane the projection flips: no bound from the corners.
        if (c.w <= 1e-6f) return whole;
        float px = (c.x / c.w * 0.5f + 0.5f) * static_cast<float>(width);
        float py = (c.y / c.w * 0.5f + 0.5f) * static_cast<float>(height);
        min_x = std::min(min_x, px);
        max_x = std::max(max_x, px);
        min_y = std::min(min_y, py);
        max_y = std::max(max_y, py);
    }
    return covering(min_x, min_y, max_x, max_y, width, height);
}

PixelRect projected_ball(const glm::vec3& center_view, float radius, const glm::mat4& projection, int width,
                         int height) {
    const PixelRect whole{0, 0, width, height};
    // glm::perspective, perhaps shifted (Camera::shift): x_ndc = P00 * x / -z - P20,
    // y_ndc = P11 * y / -z - P21; any other projection gets no bound.
    const glm::mat4& p = projection;
    if (p[2][3] != -1.0f || p[0][1] != 0.0f || p[1][0] != 0.0f || p[3][0] != 0.0f || p[3][1] != 0.0f ||
        p[0][3] != 0.0f || p[1][3] != 0.0f || p[3][3] != 0.0f)
        return whole;
    float x_lo, x_hi, y_lo, y_hi;
    const float depth = -center_view.z;
    if (!tangent_span(center_view.x, depth, radius, x_lo, x_hi) ||
        !tangent_span(center_view.y, depth, radius, y_lo, y_hi))
        return whole;
    auto to_px = [](float ndc, int size) { return (ndc * 0.5f + 0.5f) * static_cast<float>(size); };
    const float px0 = to_px(p[0][0] * x_lo - p[2][0], width), px1 = to_px(p[0][0] * x_hi - p[2][0], width);
    const float py0 = to_px(p[1][1] * y_lo - p[2][1], height), py1 = to_px(p[1][1] * y_hi - p[2][1], height);
    return covering(px0, py0, px1, py1, width, height);
}

PixelRect intersect(const PixelRect& a, const PixelRect& b) {
    int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
    int x1 = std::min(a.x + a.width, b.x + b.width), y1 = std::min(a.y + a.height, b.y + b.height);
    if (a.empty() || b.empty() || x1 <= x0 || y1 <= y0) return {};
    return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace furlab
