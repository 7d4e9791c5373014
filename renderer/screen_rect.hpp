// screen_rect.hpp: the pixel rectangle a box of model space can cover on screen. The
// post passes run inside it only (scissored): outside, the frame is background, which
// a clear writes for much less than two full-screen filter passes cost on llvmpipe.
// Plain maths, no GL, so it is unit-tested on its own.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace furlab {

struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;  // GL window coordinates (y up)
    bool empty() const { return width <= 0 || height <= 0; }
    // Grown by `dx`, `dy` pixels on each side and clipped to a w x h target.
    PixelRect grown(int dx, int dy, int w, int h) const;
};

// The pixels of a `width` x `height` target that the box [lo, hi] can touch once
// transformed by `clip_from_box` (projection * view * model), plus one pixel of
// rasterisation slack on each side. Conservative: if a corner lies behind the eye
// the box may wrap round the screen, and the whole target is returned. Empty when
// the box is entirely off screen.
PixelRect projected_box(const glm::vec3& lo, const glm::vec3& hi, const glm::mat4& clip_from_box, int width,
                        int height);

// The same for a ball of `radius` round `center_view` (in view space: the eye at the
// origin looking down -z) under the perspective `projection` (Camera's, shifted or
// not): exact, from
// the lines through the eye that touch the ball. A box of a round model is much
// larger on screen than the model; the renderer intersects both. The whole target
// if the eye is inside or level with the ball, or the projection is another kind.
PixelRect projected_ball(const glm::vec3& center_view, float radius, const glm::mat4& projection, int width,
                         int height);

// Pixels in both.
PixelRect intersect(const PixelRect& a, const PixelRect& b);

}  // namespace furlab
