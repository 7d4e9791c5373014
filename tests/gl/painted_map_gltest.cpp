// painted_map_gltest.cpp: a map painted in memory (the editor's Groom mode) reaches
// its texture by the texels each change touched: after several partial changes the
// texture's base level is byte for byte the one a whole upload of the final map
// gives, and every mipmap level above it within 3 of the GL's own (each level
// rounds its 2x2 mean; the GL may round otherwise); a change the
// log no longer holds uploads the map whole.
#include "assets/asset_cache.hpp"
#include "renderer/map_textures.hpp"
#include "tests/gl/gl_environment.hpp"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cstdlib>

using namespace furlab;

namespace {
// Level `level` of texture `tex`, as RGBA8.
std::vector<uint8_t> level_of(GLuint tex, int level, int& w, int& h) {
    glBindTexture(GL_TEXTURE_2D, tex);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
    std::vector<uint8_t> out(static_cast<size_t>(w) * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    return out;
}

Image grey(int size, uint8_t v) {
    Image img;
    img.width = img.height = size;
    img.rgba.assign(static_cast<size_t>(size) * size * 4, v);
    return img;
}

// Paints a square of `img` (rows top first) and returns it as the cache's rectangle.
AssetCache::PaintRect paint(Image& img, int x0, int y0, int side, uint8_t r, uint8_t g) {
    for (int y = y0; y < y0 + side; ++y)
        for (int x = x0; x < x0 + side; ++x) {
            uint8_t* t = img.at(x, y);
            t[0] = r;
            t[1] = g;
            t[2] = static_cast<uint8_t>((x * 7 + y * 3) & 255);
        }
    return {x0, y0, x0 + side - 1, y0 + side - 1};
}
}  // namespace

TEST(PaintedMap, PartialUploadsGiveTheTextureAWholeUploadGives) {
    test::renderer();  // the shared context
    AssetCache painted, whole;
    MapTextures painted_tex, whole_tex;
    Image img = grey(256, 128);
    painted.put_map("groom:0:comb", img);
    std::string e;
    const uint64_t id = painted.map("groom:0:comb", e)->id;
    ASSERT_NE(painted_tex.texture("groom:0:comb", painted, e), 0u) << e;
    // Three dabs, each drawn before the next, and two at once.
    const AssetCache::PaintRect rects[] = {paint(img, 10, 20, 30, 200, 40), paint(img, 100, 7, 17, 30, 250),
                                           paint(img, 31, 41, 64, 90, 90), paint(img, 200, 200, 56, 1, 2),
                                           paint(img, 0, 250, 6, 255, 255)};
    for (int i = 0; i < 5; ++i) {
        painted.put_map("groom:0:comb", img, &rects[i]);
        if (i != 3) {
            ASSERT_NE(painted_tex.texture("groom:0:comb", painted, e), 0u) << e;
        }
    }
    EXPECT_EQ(painted.map("groom:0:comb", e)->id, id) << "a partial change keeps the map's id";
    whole.put_map("groom:0:comb", img);
    const GLuint a = painted_tex.texture("groom:0:comb", painted, e), b = whole_tex.texture("groom:0:comb", whole, e);
    int wa = 0, ha = 0, wb = 0, hb = 0;
    EXPECT_EQ(level_of(a, 0, wa, ha), level_of(b, 0, wb, hb));
    for (int level = 1; level <= 8; ++level) {
        const std::vector<uint8_t> la = level_of(a, level, wa, ha), lb = level_of(b, level, wb, hb);
        ASSERT_EQ(wa, wb);
        ASSERT_EQ(la.size(), lb.size());
        int worst = 0;
        for (size_t i = 0; i < la.size(); ++i) worst = std::max(worst, std::abs(la[i] - lb[i]));
        EXPECT_LE(worst, 3) << "mip level " << level;  // rounding, a unit a level at most
    }
}

TEST(PaintedMap, AChangeTheLogNoLongerHoldsUploadsTheMapWhole) {
    test::renderer();
    AssetCache cache, whole;
    MapTextures tex, whole_tex;
    Image img = grey(64, 255);
    cache.put_map("groom:0:length", img);
    std::string e;
    ASSERT_NE(tex.texture("groom:0:length", cache, e), 0u);
    for (int i = 0; i < 100; ++i) {  // more than the log keeps, none drawn
        const AssetCache::PaintRect r = paint(img, i % 60, (i * 3) % 60, 4, static_cast<uint8_t>(i), 9);
        cache.put_map("groom:0:length", img, &r);
    }
    whole.put_map("groom:0:length", img);
    int w = 0, h = 0;
    EXPECT_EQ(level_of(tex.texture("groom:0:length", cache, e), 0, w, h),
              level_of(whole_tex.texture("groom:0:length", whole, e), 0, w, h));
    // The alpha is the luminance, as for a map read from a file.
    const uint8_t* t = cache.map("groom:0:length", e)->image.at(0, 0);
    EXPECT_EQ(t[3], static_cast<uint8_t>(std::lround(0.2126 * t[0] + 0.7152 * t[1] + 0.0722 * t[2])));
}
