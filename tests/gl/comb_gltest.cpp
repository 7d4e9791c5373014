// comb_gltest.cpp: the comb (comb_direction, comb_strength, comb_map, comb_follow;
// shaders/comb.glsl) in real frames. On a combed sphere the strands run along the
// comb's projection: the dominant orientation of the image's gradients over the
// middle of the sphere (a structure tensor) lies within 15 degrees of it, with the
// shells and with the march, and its coherence grows with the strength. A flow map
// combs along the surface's +s as its red says; a neutral map (128) and a coat that
// does not follow draw exactly what no comb draws. Captured from the real shell.vert,
// combed strands keep their length and never go under the skin, whatever the wind
// and gravity do against the comb.
#include "assets/image_io.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"
#include "tests/gl/gl_test_files.hpp"
#include "tests/gl/shell_capture.hpp"
#include "tests/test_files.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

constexpr int kSize = 320;

Look combed(glm::vec3 direction, float strength) {
    Look p = test::seed_lit();
    p.motion.wind_strength = 0.0f;  // the comb alone
    p.motion.gravity = 0.0f;
    p.scene.comb_direction = direction;
    p.scene.comb_strength = strength;
    return p;
}

Image render(const Look& p) { return test::render_image(p, test::default_camera(Look{}, kSize, kSize), kSize, kSize); }

struct Orientation {
    double degrees;    // of the strands (across the dominant gradient), 0 = image x, in [0, 180)
    double coherence;  // 0: no direction, 1: all gradients parallel
};

// The structure tensor of the luminance over the square of side `side` about the
// image's centre, the shading's slow change (a 9x9 mean) taken out first: the strands'
// edges are what is measured, not the light's falloff over the sphere.
Orientation strand_orientation(const Image& img, int side = 72) {
    auto raw = [&](int x, int y) {
        const uint8_t* p = img.at(x, y);
        return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    };
    auto lum = [&](int x, int y) {
        double mean = 0;
        for (int dy = -4; dy <= 4; ++dy)
            for (int dx = -4; dx <= 4; ++dx) mean += raw(x + dx, y + dy);
        return raw(x, y) - mean / 81.0;
    };
    double j11 = 0, j22 = 0, j12 = 0;
    const int x0 = img.width / 2 - side / 2, y0 = img.height / 2 - side / 2;
    for (int y = y0; y < y0 + side; ++y)
        for (int x = x0; x < x0 + side; ++x) {
            const double gx = 0.5 * (lum(x + 1, y) - lum(x - 1, y)), gy = 0.5 * (lum(x, y + 1) - lum(x, y - 1));
            j11 += gx * gx;
            j22 += gy * gy;
            j12 += gx * gy;
        }
    const double gradient = 0.5 * std::atan2(2.0 * j12, j11 - j22) * 180.0 / std::numbers::pi;
    double strands = std::fmod(gradient + 90.0 + 360.0, 180.0);
    const double coherence = std::sqrt((j11 - j22) * (j11 - j22) + 4.0 * j12 * j12) / std::max(j11 + j22, 1e-9);
    return {strands, coherence};
}

// The comb's direction on the sphere's point nearest the eye, in the image (degrees,
// 0 = x, rows downwards), in [0, 180).
double projected_comb(glm::vec3 comb) {
    const Camera cam = test::default_camera(Look{}, kSize, kSize);
    const glm::mat4 vp = cam.projection(1.0f) * cam.view();
    const glm::vec3 n = glm::normalize(cam.eye() - cam.target);
    const glm::vec3 front = cam.target + n, along = glm::normalize(comb - n * glm::dot(comb, n));
    auto ndc = [&](glm::vec3 p) {
        const glm::vec4 c = vp * glm::vec4(p, 1.0f);
        return glm::vec2(c) / c.w;
    };
    const glm::vec2 d = ndc(front + 0.01f * along) - ndc(front);
    return std::fmod(std::atan2(-d.y, d.x) * 180.0 / std::numbers::pi + 360.0, 180.0);
}

double angle_between(double a, double b) {
    const double d = std::fmod(std::abs(a - b), 180.0);
    return std::min(d, 180.0 - d);
}

fs::path write_flow(const std::string& name, uint8_t r, uint8_t g) {
    Image img;
    img.width = 16;
    img.height = 16;
    img.rgba.assign(16 * 16 * 4, 255);
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        img.rgba[i] = r;
        img.rgba[i + 1] = g;
        img.rgba[i + 2] = 128;
    }
    const fs::path file = test::once_dir("comb-gl") / name;
    std::string err;
    EXPECT_TRUE(write_png(file.string(), img, err)) << err;
    return file;
}

}  // namespace

TEST(Comb, StrandsRunAlongTheCombsProjectionWithBothMethods) {
    for (Method method : {Method::shells, Method::march})
        for (glm::vec3 comb : {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(1, 1, 0)}) {
            Look p = combed(comb, 0.8f);
            p.view.method = method;
            const Orientation o = strand_orientation(render(p));
            const double want = projected_comb(comb);
            std::cout << "[ figures  ] " << (method == Method::march ? "march" : "shells") << ", comb " << comb.x << ","
                      << comb.y << "," << comb.z << ": strands at " << o.degrees << " deg, the comb's projection at "
                      << want << ", coherence " << o.coherence << "\n";
            EXPECT_LT(angle_between(o.degrees, want), 15.0) << "comb " << comb.x << "," << comb.y << "," << comb.z;
        }
}

TEST(Comb, CoherenceGrowsWithTheStrength) {
    double last = -1.0;
    for (float strength : {0.0f, 0.3f, 0.6f, 0.9f}) {
        const Orientation o = strand_orientation(render(combed(glm::vec3(1, 0, 0), strength)));
        std::cout << "[ figures  ] strength " << strength << ": coherence " << o.coherence << " at " << o.degrees
                  << " deg\n";
        EXPECT_GT(o.coherence, last) << "strength " << strength;
        last = o.coherence;
    }
}

TEST(Comb, ANeutralMapAndACoatThatDoesNotFollowChangeNothing) {
    const Image bare = render(combed(glm::vec3(1, 0, 0), 0.0f));
    const Image along_x = render(combed(glm::vec3(1, 0, 0), 0.6f));
    ASSERT_NE(bare.rgba, along_x.rgba) << "the comb must show";
    Look neutral = combed(glm::vec3(1, 0, 0), 0.6f);
    neutral.scene.comb_map = write_flow("neutral.png", 128, 128).string();
    EXPECT_EQ(render(neutral).rgba, along_x.rgba) << "a neutral flow map leans nothing";
    Look standing = combed(glm::vec3(1, 0, 0), 0.6f);
    standing.coats[0].comb_follow = 0.0f;
    EXPECT_EQ(render(standing).rgba, bare.rgba) << "a coat that does not follow the comb stands up";
}

TEST(Comb, AFlowMapCombsAlongTheSurfacesS) {
    // Red 255: +s everywhere, with no direction of the comb's own. The sphere's s runs
    // round its axis (y), so at its front the strands lie along the image's x.
    Look p = combed(glm::vec3(0.0f), 0.8f);
    p.scene.comb_map = write_flow("along-s.png", 255, 128).string();
    const Orientation o = strand_orientation(render(p));
    std::cout << "[ figures  ] flow map +s: strands at " << o.degrees << " deg, coherence " << o.coherence << "\n";
    EXPECT_LT(angle_between(o.degrees, projected_comb(glm::vec3(1, 0, 0))), 15.0);
    EXPECT_GT(o.coherence, strand_orientation(render(combed(glm::vec3(0.0f), 0.8f))).coherence);
}

TEST(Comb, CombedStrandsKeepTheirLengthAndNeverGoUnderTheSkin) {
    GpuMesh& mesh = test::renderer().mesh_for(Look{});
    const size_t nverts = mesh.mesh().vertices.size();
    for (float strength : {0.5f, 1.0f})
        for (float gravity : {0.0f, 1.0f})
            for (float wind : {0.0f, 1.0f}) {
                // Combed up, the gravity pulling down and the wind blowing against it.
                Look p = combed(glm::vec3(0, 1, 0), strength);
                p.motion.gravity = gravity;
                p.motion.wind_strength = wind;
                p.motion.wind_direction = glm::vec3(-1, -1, 0);
                const int layers = p.view.shells + 1;
                const std::vector<glm::vec4> pos = test::capture_shells(mesh, p, {}, {}, 0.4);
                ASSERT_FALSE(pos.empty());
                double worst = 0, lowest = 1e9, lean = 0;
                for (size_t v = 0; v < nverts; ++v) {
                    const glm::vec3 root(pos[v]), n = mesh.mesh().vertices[v].normal;
                    double len = 0;
                    for (int k = 0; k + 1 < layers; ++k) {
                        len += glm::length(glm::vec3(pos[(k + 1) * nverts + v] - pos[k * nverts + v]));
                        lowest = std::min<double>(lowest, glm::dot(glm::vec3(pos[(k + 1) * nverts + v]) - root, n));
                    }
                    worst = std::max(worst, std::abs(len / p.coats[0].length - 1.0));
                    lean = std::max<double>(lean, 1.0 - glm::dot(glm::vec3(pos[p.view.shells * nverts + v]) - root, n) /
                                                            p.coats[0].length);
                }
                const std::string what = "strength " + std::to_string(strength) + " gravity " + std::to_string(gravity) +
                                         " wind " + std::to_string(wind);
                EXPECT_LT(worst, 0.01) << what << ": a strand's length changed";
                EXPECT_GE(lowest, -1e-5) << what << ": a strand went under the skin";
                // 80 degrees at full strength: the tips at cos 80 = 0.17 of the length.
                if (wind == 0 && gravity == 0) {
                    EXPECT_GT(lean, 0.2) << what << ": the comb laid no strand down";
                }
            }
}
