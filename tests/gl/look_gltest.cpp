// look_gltest.cpp: each feature of the seed's look changes the picture where it
// should and nowhere else: wind bends without stretching (shell positions read back
// with transform feedback), wind follows --time, fins act only near the silhouette,
// the edge blur leaves the interior alone, the background polygon is sphere-only,
// noise in the shader matches the noise texture, and the noise texture follows the
// frequency, and tabby stripes band the coat.
#include "renderer/uniform_blocks.hpp"
#include "renderer/shader_program.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"
#include "tests/gl/shell_capture.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <filesystem>
#include <fstream>

using namespace furlab;

namespace {

Image render(const Look& p, int w, int h, double time = 0.0) {
    Look framing = p;  // same camera for every variant of a test
    framing.coats[0].length = 0.12f;
    return test::render_image(p, test::default_camera(framing, w, h), w, h, time);
}

// Mean absolute channel difference inside / outside a disc about the image centre.
struct Split {
    double inside = 0, outside = 0;
    int changed_inside = 0;
};
Split diff(const Image& a, const Image& b, double radius) {
    Split s;
    size_t ni = 0, no = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            double r = std::hypot(x + 0.5 - a.width / 2.0, y + 0.5 - a.height / 2.0);
            int d = 0, worst = 0;
            for (int c = 0; c < 3; ++c) {
                int e = std::abs(a.at(x, y)[c] - b.at(x, y)[c]);
                d += e;
                worst = std::max(worst, e);
            }
            if (r < radius) {
                s.inside += d;
                ++ni;
                s.changed_inside += worst > 1;
            } else {
                s.outside += d;
                ++no;
            }
        }
    s.inside /= 3.0 * ni;
    s.outside /= 3.0 * no;
    return s;
}

Look calm() {
    Look p = test::seed_lit();
    p.motion.wind_strength = 0;
    p.motion.gravity = 0;
    return p;
}

}  // namespace

TEST(Wind, StrandsBendWithoutStretching) {
    // Shell positions of every sphere vertex for layers 0..N, captured from the real
    // shell.vert; the polyline through a vertex's layers must stay the fur length.
    GpuMesh& mesh = test::renderer().mesh_for(Look{});
    const size_t nverts = mesh.mesh().vertices.size();
    for (float strength : {0.0f, 0.3f, 1.0f})
        for (float gravity : {0.0f, 0.6f})
            for (double time : {0.0, 0.7, 3.1}) {
                Look p = test::seed_lit();
                p.motion.wind_strength = strength;
                p.motion.gravity = gravity;
                p.motion.wind_turbulence = 1.0f;
                const int layers = p.view.shells + 1;
                const std::vector<glm::vec4> pos = test::capture_shells(mesh, p, {}, {}, time);  // the eye at z 5
                ASSERT_FALSE(pos.empty());
                double worst = 0, max_bend = 0;
                for (size_t v = 0; v < nverts; ++v) {
                    double len = 0;
                    for (int k = 0; k + 1 < layers; ++k)
                        len += glm::length(glm::vec3(pos[(k + 1) * nverts + v] - pos[k * nverts + v]));
                    worst = std::max(worst, std::abs(len / p.coats[0].length - 1.0));
                    glm::vec3 straight = mesh.mesh().vertices[v].normal * p.coats[0].length;
                    glm::vec3 tip = glm::vec3(pos[p.view.shells * nverts + v] - pos[v]);
                    max_bend = std::max<double>(max_bend, glm::length(tip - straight));
                }
                EXPECT_LT(worst, 0.01) << "strength " << strength << " gravity " << gravity << " time " << time;
                if (strength > 0 || gravity > 0) EXPECT_GT(max_bend, 0.2 * p.coats[0].length) << "the wind must bend the strands";
                else EXPECT_LT(max_bend, 1e-5);
            }
}

TEST(Wind, OffIsStillAndOnMovesWithTime) {
    Look still = calm();
    EXPECT_EQ(render(still, 160, 120, 0.0).rgba, render(still, 160, 120, 2.5).rgba);
    Look windy;
    windy.motion.wind_strength = 0.6f;
    EXPECT_NE(render(windy, 160, 120, 0.0).rgba, render(windy, 160, 120, 2.5).rgba);
    // Gravity alone droops but does not move.
    Look droop = calm();
    droop.motion.gravity = 0.5f;
    EXPECT_EQ(render(droop, 160, 120, 0.0).rgba, render(droop, 160, 120, 2.5).rgba);
    EXPECT_NE(render(droop, 160, 120, 0.0).rgba, render(still, 160, 120, 0.0).rgba);
}

TEST(Silhouette, FinsChangeTheContourAndLeaveTheInteriorAlone) {
    Look none = calm(), fins = calm();
    none.view.silhouette = Silhouette::none;
    fins.view.silhouette = Silhouette::fins;
    Image a = render(none, 320, 240), b = render(fins, 320, 240);
    // The sphere's disc is about 100 px in radius here; its inner 70% shows no fin.
    Split s = diff(a, b, 70);
    EXPECT_EQ(s.changed_inside, 0);
    // Measured 0.33: 0.91 before the fins' roots were faded in over more of their
    // height and shaded lighter (see fin.frag), which made them match the shells'
    // edge better and so differ less from no fins; 0 without fins.
    EXPECT_GT(s.outside, 0.2) << "fins must add fur at the contour";
}

TEST(Silhouette, FinsWorkOnTheTeapot) {
    Look none = calm(), fins = calm();
    none.scene.model = fins.scene.model = Model::teapot;
    none.view.silhouette = Silhouette::none;
    fins.view.silhouette = Silhouette::fins;
    EXPECT_NE(render(none, 320, 240).rgba, render(fins, 320, 240).rgba);
}

TEST(Silhouette, BackgroundPolygonIsSphereOnly) {
    Look none = calm(), poly = calm();
    none.view.silhouette = Silhouette::none;
    poly.view.silhouette = Silhouette::background_polygon;
    Image a = render(none, 320, 240), b = render(poly, 320, 240);
    Split s = diff(a, b, 70);
    EXPECT_EQ(s.changed_inside, 0);
    EXPECT_GT(s.outside, 0.05);  // a soft fringe in a ring a few pixels wide
    EXPECT_TRUE(test::renderer().notes().empty());
    // On the teapot: fins instead, and a note saying so.
    poly.scene.model = Model::teapot;
    Look fins = poly;
    fins.view.silhouette = Silhouette::fins;
    Image c = render(poly, 160, 120);
    ASSERT_EQ(test::renderer().notes().size(), 1u);
    EXPECT_NE(test::renderer().notes()[0].find("sphere only"), std::string::npos);
    EXPECT_EQ(c.rgba, render(fins, 160, 120).rgba);
}

TEST(Blur, EdgesLeaveTheInteriorAndFullBlursIt) {
    Look none = calm(), edges = calm(), full = calm();
    none.view.blur = Blur::none;
    edges.view.blur = Blur::edges;
    full.view.blur = Blur::full;
    Image a = render(none, 320, 240), b = render(edges, 320, 240), c = render(full, 320, 240);
    Split se = diff(a, b, 80), sf = diff(a, c, 80);
    EXPECT_EQ(se.changed_inside, 0) << "blur=edges must leave the interior within 1/255";
    EXPECT_GT(se.outside, 0.05);
    EXPECT_GT(sf.inside, 1.0) << "blur=full blurs everything";
}

TEST(Noise, InShaderMatchesTexture) {
    Look tex = calm(), shader = calm();
    shader.view.noise_in_shader = true;
    Image a = render(tex, 320, 240), b = render(shader, 320, 240);
    Split s = diff(a, b, 1e9);
    // The same lattice and hash: only filtering and 8-bit storage differ.
    EXPECT_LT(s.inside, 2.0);
    Look plain = calm();
    plain.coats[0].noise_distortion = 0;
    plain.coats[0].noise_frequency_variation = 0;
    EXPECT_GT(diff(a, render(plain, 320, 240), 1e9).inside, 2.0 * s.inside) << "noise must change the fur";
}

TEST(Noise, TextureFollowsFrequencyAndSize) {
    Look p = calm();
    render(p, 32, 24);
    EXPECT_EQ(test::renderer().noise_texture_size(), 512);
    p.coats[0].frequency = 1000;
    render(p, 32, 24);
    EXPECT_EQ(test::renderer().noise_texture_size(), 2048);
    p.view.noise_size = 64;
    render(p, 32, 24);
    EXPECT_EQ(test::renderer().noise_texture_size(), 64);
    // Another seed, another pattern.
    Look q = calm(), r = calm();
    r.view.noise_seed = 99;
    EXPECT_NE(render(q, 160, 120).rgba, render(r, 160, 120).rgba);
}

// Tabby stripes (shaders/markings.glsl, shader parameters): at 0 the coat is drawn
// exactly as without them; on, dark bands cross the sphere, in the shells and in the
// march alike: some columns of the coat much darker than without, others nearly as
// bright.
TEST(Look, TabbyStripesBandTheCoatAndAtZeroChangeNothing) {
    const int w = 160, h = 120;
    for (const char* method : {"shells", "march"}) {
        Look plain = test::seed_lit();
        plain.motion.wind_strength = 0;
        plain.motion.gravity = 0;
        plain.view.method = std::string(method) == "march" ? Method::march : Method::shells;
        Look zero = plain, striped = plain;
        zero.shader_params["u_stripes"] = ShaderParamValue{{0.0f}};
        striped.shader_params["u_stripes"] = ShaderParamValue{{1.0f}};
        striped.shader_params["u_stripe_count"] = ShaderParamValue{{6.0f}};
        const Image a = render(plain, w, h), b = render(zero, w, h), c = render(striped, w, h);
        EXPECT_EQ(test::mean_abs_diff(a, b), 0.0) << method << ": stripes at 0 changed the picture";
        // Brightness of each column of the middle band, striped over plain.
        double lo = 1e9, hi = 0;
        for (int x = w / 2 - 30; x < w / 2 + 30; ++x) {
            double sa = 0, sc = 0;
            for (int y = h / 2 - 15; y < h / 2 + 15; ++y)
                for (int k = 0; k < 3; ++k) {
                    sa += a.rgba[(static_cast<size_t>(y) * w + x) * 4 + k];
                    sc += c.rgba[(static_cast<size_t>(y) * w + x) * 4 + k];
                }
            const double ratio = sc / std::max(sa, 1.0);
            lo = std::min(lo, ratio);
            hi = std::max(hi, ratio);
        }
        std::cout << "[ measured ] " << method << ": striped over plain, by column: " << lo << " to " << hi << "\n";
        EXPECT_LT(lo, 0.6) << method << ": no dark band";
        EXPECT_GT(hi, 0.85) << method << ": no light band between the dark ones";
    }
}
