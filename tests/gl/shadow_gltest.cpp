// shadow_gltest.cpp: the key light's shadow (shadows on). With the key light from
// the camera, nothing visible is behind the model from the light: the picture is
// the one without shadows, within rounding (no shadow acne on the lit skin). With
// the key from the side of the teapot's spout, the spout and the body shadow the
// fur behind them: a part of the coat darkens and nothing brightens, in both methods.
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace furlab;

namespace {

constexpr int kW = 240, kH = 180;

Image render(const Look& p) { return test::render_image(p, test::default_camera(p, kW, kH), kW, kH); }

double luminance(const uint8_t* px) { return 0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2]; }

Look teapot(Method m, glm::vec3 light) {
    Look p = test::seed_lit();
    p.scene.model = Model::teapot;
    p.view.method = m;
    p.motion.wind_strength = p.motion.gravity = 0.0f;
    p.scene.light_dir = light;
    p.scene.light_follows_camera = true;  // (x right, y up, z towards the viewer)
    return p;
}

struct Change {
    double darkened = 0;  // the share of the frame's pixels darker by more than 15
    double brightest = 0;  // the most a pixel grew lighter
    double mean = 0;      // the mean change (of 255)
};

Change shadowed(Look p) {
    const Image off = render(p);
    p.scene.shadows = true;
    const Image on = render(p);
    Change c;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const double d = luminance(off.at(x, y)) - luminance(on.at(x, y));
            c.darkened += d > 15.0;
            c.brightest = std::max(c.brightest, -d);
            c.mean += std::abs(d);
        }
    c.darkened /= kW * kH;
    c.mean /= kW * kH;
    return c;
}

}  // namespace

TEST(Shadows, AKeyFromTheCameraShadowsNothingInView) {
    for (Method m : {Method::shells, Method::march}) {
        const Change c = shadowed(teapot(m, {0.0f, 0.1f, 1.0f}));
        std::printf("[ figures  ] method %d, key from the camera: mean change %.3f, %.4f darkened\n", int(m), c.mean,
                    c.darkened);
        EXPECT_LT(c.mean, 0.5) << "method " << int(m);
        EXPECT_LT(c.darkened, 0.002) << "method " << int(m);
    }
}

TEST(Shadows, AKeyFromTheSideShadowsTheCoatBehindTheModel) {
    for (Method m : {Method::shells, Method::march}) {
        const Change c = shadowed(teapot(m, {1.0f, 0.15f, -0.35f}));
        std::printf("[ figures  ] method %d, key from the spout's side: %.4f of the frame darkened, mean %.2f, "
                    "brightest %.1f\n", int(m), c.darkened, c.mean, c.brightest);
        EXPECT_GT(c.darkened, 0.01) << "method " << int(m);
        EXPECT_LT(c.brightest, 2.0) << "a shadow never lights";
    }
}

// The shadow map is drawn again only when the light, the model, its placement or its
// pose changed (renderer_shadow.cpp): each frame here, after another look's, is the
// frame drawn once the renderer has forgotten its map (a shader reload forgets it).
TEST(Shadows, AKeptShadowMapIsTheOneAFreshRendererDraws) {
    Look side = teapot(Method::shells, {1.0f, 0.15f, -0.35f});
    side.scene.shadows = true;
    Look front = side;
    front.scene.light_dir = {0.0f, 0.1f, 1.0f};
    Look turned = side;
    turned.scene.model_rotation = {0.0f, 40.0f, 0.0f};
    const Camera cam = test::default_camera(side, kW, kH);
    for (const Look* p : {&side, &front, &side, &turned, &side}) {
        const Image kept = test::render_image(*p, cam, kW, kH);
        std::vector<ShaderDiagnostic> diags;
        ASSERT_TRUE(test::renderer().reload_shaders(*p, diags));
        const Image drawn = test::render_image(*p, cam, kW, kH);
        EXPECT_EQ(test::mean_abs_diff(kept, drawn), 0.0);
    }
}
