// render_gltest.cpp: whole frames through the real passes: the sphere and the teapot
// are covered with fur that has strand-scale detail, the sphere shows no seam where
// its s wraps, the look does not depend on the image size in analytic tilt mode, and
// the same inputs give the same pixels, also after another renderer drew in the same
// context.
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"

#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

using namespace furlab;

namespace {

Image render(const Look& p, int w, int h, const Camera* camera = nullptr) {
    return test::render_image(p, camera ? *camera : test::default_camera(p, w, h), w, h);
}

float luma(const uint8_t* px) { return 0.299f * px[0] + 0.587f * px[1] + 0.114f * px[2]; }

struct Stats {
    double coverage = 0;      // fraction of pixels that are not background
    double detail = 0;        // mean |Laplacian| of luma over covered pixels
    double mean_luma = 0;     // over covered pixels
    int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
};

Stats stats(const Image& img, const Look& p) {
    Stats s;
    const uint8_t bg[3] = {static_cast<uint8_t>(std::lround(p.scene.background.r * 255)),
                           static_cast<uint8_t>(std::lround(p.scene.background.g * 255)),
                           static_cast<uint8_t>(std::lround(p.scene.background.b * 255))};
    size_t covered = 0, inner = 0;
    for (int y = 1; y < img.height - 1; ++y)
        for (int x = 1; x < img.width - 1; ++x) {
            const uint8_t* px = img.at(x, y);
            if (std::abs(px[0] - bg[0]) + std::abs(px[1] - bg[1]) + std::abs(px[2] - bg[2]) <= 3) continue;
            ++covered;
            s.mean_luma += luma(px);
            s.min_x = std::min(s.min_x, x);
            s.max_x = std::max(s.max_x, x);
            s.min_y = std::min(s.min_y, y);
            s.max_y = std::max(s.max_y, y);
            float lap = 4 * luma(px) - luma(img.at(x - 1, y)) - luma(img.at(x + 1, y)) - luma(img.at(x, y - 1)) -
                        luma(img.at(x, y + 1));
            s.detail += std::abs(lap);
            ++inner;
        }
    s.coverage = static_cast<double>(covered) / (static_cast<double>(img.width) * img.height);
    if (inner) s.detail /= inner;
    if (covered) s.mean_luma /= covered;
    return s;
}

}  // namespace

TEST(Render, SphereIsCoveredWithStrands) {
    Look p;
    Stats s = stats(render(p, 640, 480), p);
    // A disc of radius about 0.8 of half the height: pi * 192^2 / (640 * 480) = 0.38.
    EXPECT_GT(s.coverage, 0.30);
    EXPECT_LT(s.coverage, 0.50);
    // Centred: the box of covered pixels is symmetric to a few pixels.
    EXPECT_NEAR((s.min_x + s.max_x) / 2.0, 320, 8);
    EXPECT_NEAR((s.min_y + s.max_y) / 2.0, 240, 8);
    // Strands: per-pixel variation far above a smooth shaded sphere's.
    Look bald = p;
    bald.view.shells = 1;
    bald.coats[0].normal_tilt = 0;
    bald.view.silhouette = Silhouette::none;
    bald.view.blur = Blur::none;
    Stats smooth = stats(render(bald, 640, 480), bald);
    EXPECT_GT(s.detail, 4.0);
    EXPECT_GT(s.detail, 3.0 * smooth.detail) << "fur " << s.detail << " vs smooth " << smooth.detail;
}

TEST(Render, TeapotIsCoveredWithStrands) {
    Look p;
    p.scene.model = Model::teapot;
    Stats s = stats(render(p, 640, 480), p);
    EXPECT_GT(s.coverage, 0.15);
    // Wider than tall, like a teapot (spout and handle).
    EXPECT_GT(s.max_x - s.min_x, 1.4 * (s.max_y - s.min_y));
    EXPECT_GT(s.detail, 4.0);
}

TEST(Render, SphereShowsNoSeamAtItsMeridian) {
    // Looking straight at the meridian s = 0/1 (model +x). A seam there is a column
    // where the image changes more from one pixel to the next than it does anywhere
    // else around it: with the seed's sin(2 f s), 2 f over one turn of s is not a
    // whole number of turns and the strands jump by 3.6 radians of phase (the
    // meridian's difference was 1.8 times the largest elsewhere); the rounded s
    // frequency closes the pattern.
    Look p;
    p.view.blur = Blur::none;
    const int w = 640, h = 480;
    Camera cam = test::renderer().default_camera(p, static_cast<float>(w) / h);
    cam.yaw = glm::radians(90.0f);
    cam.pitch = 0.0f;
    Image img = render(p, w, h, &cam);
    // Where the meridian and its latitudes +-30 degrees land in the image.
    glm::mat4 view_proj = cam.projection(static_cast<float>(w) / h) * cam.view();
    auto pixel = [&](glm::vec3 q) {
        glm::vec4 c = view_proj * glm::vec4(q, 1.0f);
        return glm::vec2((c.x / c.w * 0.5f + 0.5f) * w - 0.5f, (0.5f - c.y / c.w * 0.5f) * h - 0.5f);
    };
    const float lat = glm::radians(30.0f);
    glm::vec2 top = pixel({std::cos(lat), std::sin(lat), 0}), bottom = pixel({std::cos(lat), -std::sin(lat), 0});
    const int seam = static_cast<int>(std::floor(pixel({1, 0, 0}).x));  // between seam and seam + 1
    ASSERT_GT(seam, 100);
    ASSERT_LT(seam, w - 100);
    // Mean difference between column x and x + 1 over those rows.
    auto column_step = [&](int x) {
        double sum = 0;
        int rows = 0;
        for (int y = static_cast<int>(top.y); y <= static_cast<int>(bottom.y); ++y, ++rows)
            sum += std::abs(luma(img.at(x + 1, y)) - luma(img.at(x, y)));
        return sum / rows;
    };
    double at_seam = std::max({column_step(seam - 1), column_step(seam), column_step(seam + 1)});
    double elsewhere = 0;
    for (int d = 4; d <= 60; ++d) elsewhere = std::max({elsewhere, column_step(seam - d), column_step(seam + d)});
    std::printf("[ figures  ] column step at the meridian %.2f, largest within 60 px of it %.2f (ratio %.2f)\n", at_seam,
                elsewhere, at_seam / elsewhere);
    EXPECT_LT(at_seam, 1.3 * elsewhere);
}

TEST(Render, LongerFurReachesFurther) {
    Look p;
    Camera cam = test::renderer().default_camera(p, 320.0f / 240);
    Stats with = stats(render(p, 320, 240, &cam), p);
    p.coats[0].length = 0.0f;
    Stats flat = stats(render(p, 320, 240, &cam), p);
    EXPECT_GT(with.coverage, flat.coverage);  // fur tips reach past the surface
}

TEST(Render, SameInputsGiveSamePixels) {
    Look p;
    p.scene.model = Model::teapot;
    Image a = render(p, 200, 150);
    Image b = render(p, 200, 150);
    EXPECT_EQ(a.rgba, b.rgba);
}

TEST(Render, AnalyticTiltLookIsIndependentOfResolution) {
    // The mean brightness of the fur at 320x240 and at 960x720 (box-filtered to 320x240)
    // must agree in analytic mode; the seed's dFdx/dFdy tilt scales with pixel size.
    auto mean_luma_at = [](Look p, int scale) {
        Image img = render(p, 320 * scale, 240 * scale);
        Image small;
        small.width = 320;
        small.height = 240;
        small.rgba.assign(320 * 240 * 4, 0);
        for (int y = 0; y < 240; ++y)
            for (int x = 0; x < 320; ++x)
                for (int c = 0; c < 4; ++c) {
                    int sum = 0;
                    for (int j = 0; j < scale; ++j)
                        for (int i = 0; i < scale; ++i) sum += img.at(x * scale + i, y * scale + j)[c];
                    small.at(x, y)[c] = static_cast<uint8_t>(sum / (scale * scale));
                }
        return stats(small, p).mean_luma;
    };
    // Only the tilt may differ: no band-limiting (it adapts to the pixel size by
    // design), no post, no fins.
    Look p;
    p.coats[0].normal_tilt = 1.5f;
    p.view.antialias = false;
    p.view.blur = Blur::none;
    p.view.silhouette = Silhouette::none;
    double a1 = mean_luma_at(p, 1), a3 = mean_luma_at(p, 3);
    p.coats[0].normal_tilt_mode = NormalTiltMode::screen;
    double s1 = mean_luma_at(p, 1), s3 = mean_luma_at(p, 3);
    EXPECT_LT(std::abs(a1 - a3), 0.5 * std::abs(s1 - s3))
        << "analytic " << a1 << " vs " << a3 << ", screen " << s1 << " vs " << s3;
}

TEST(Render, TargetWithoutPixelsIsNotDrawnInto) {
    // A target whose create() failed: draw() says so instead of binding it (and its
    // offscreen post targets, made to match, would fail the same way).
    RenderTarget failed;
    std::string err;
    EXPECT_FALSE(failed.create(1 << 30, 4, err));
    Renderer& r = test::renderer();
    Look p;
    r.draw(p, r.default_camera(p, 1.0f), 0.0, failed);
    ASSERT_EQ(r.notes().size(), 1u);
    EXPECT_NE(r.notes()[0].find("nothing drawn"), std::string::npos) << r.notes()[0];
    // The next frame into a good target draws as before, post passes included.
    Image img = render(p, 64, 48);
    EXPECT_TRUE(r.notes().empty());
    EXPECT_GT(stats(img, p).coverage, 0.1);
}

// The texture units are the context's, not the renderer's: another Renderer drawing
// in the same context between two frames (the GL tests' own, the reload fixture's)
// binds its noise on the same unit, and deleting it unbinds it there. The next
// frame of the first renderer is still the frame it drew before.
TEST(Render, AnotherRendererInTheContextLeavesTheNextFrameAsItWas) {
    Look p;
    p.scene.model = Model::teapot;
    const Image first = render(p, 96, 72);
    {
        std::vector<ShaderDiagnostic> diags;
        std::unique_ptr<Renderer> other = Renderer::create(FURLAB_TEST_SHADER_DIR, diags, test::assets());
        ASSERT_TRUE(other) << (diags.empty() ? "" : diags[0].to_string());
        Look q;
        q.view.noise_seed = p.view.noise_seed + 1;  // a noise texture of its own, on the same unit
        RenderTarget t;
        std::string err;
        ASSERT_TRUE(t.create(32, 24, err)) << err;
        other->draw(q, other->default_camera(q, 32.0f / 24), 0.0, t);
    }
    EXPECT_TRUE(render(p, 96, 72).rgba == first.rgba) << "the frame changed after another renderer drew";
}

// Ctrl+C in a long command-line render: with a stop check the shells go in batches
// of Renderer::kStopCheckShells, each finished before the check. Batched or not, the
// same pixels; a check that says stop leaves the rest of the shells out and says so.
// The marched method goes in bands of rows instead, with the same guarantees.
TEST(Render, AStopCheckBatchesTheShellsWithoutChangingAPixel) {
    Look p;
    p.view.shells = 30;
    const Camera cam = test::default_camera(p, 160, 120);
    const Image whole = test::render_image(p, cam, 160, 120);
    int checks = 0;
    test::renderer().set_stop_check([&] { return ++checks < 0; });
    const Image batched = test::render_image(p, cam, 160, 120);
    EXPECT_FALSE(test::renderer().interrupted());
    EXPECT_EQ(checks, (p.view.shells - 1) / Renderer::kStopCheckShells);
    EXPECT_EQ(batched.rgba, whole.rgba);
    test::renderer().set_stop_check([] { return true; });
    const Image stopped = test::render_image(p, cam, 160, 120);
    EXPECT_TRUE(test::renderer().interrupted());
    EXPECT_GT(test::mean_abs_diff(stopped, whole), 0.1);
    // The marched method, one pass, in bands of rows.
    p.view.method = Method::march;
    test::renderer().set_stop_check({});
    const Image marched = test::render_image(p, cam, 160, 300);
    checks = 0;
    test::renderer().set_stop_check([&] { return ++checks < 0; });
    EXPECT_EQ(test::render_image(p, cam, 160, 300).rgba, marched.rgba);
    EXPECT_EQ(checks, (300 - 1) / Renderer::kStopCheckRows);
    test::renderer().set_stop_check([] { return true; });
    EXPECT_GT(test::mean_abs_diff(test::render_image(p, cam, 160, 300), marched), 0.1);
    EXPECT_TRUE(test::renderer().interrupted());
    test::renderer().set_stop_check({});
    test::render_image(p, cam, 160, 120);
    EXPECT_FALSE(test::renderer().interrupted());
}
