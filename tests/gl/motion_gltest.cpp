// motion_gltest.cpp: the fur's inertia in real frames: a still model with inertia
// looks exactly as with none; during a turn the frame differs from the rigid one and,
// long after the turn stops, equals it again pixel for pixel; strands keep their
// length under any lag (shell positions read back with transform feedback, as in
// look_gltest.cpp's wind test) and the side far from the turn's axis bends more; and
// `render --frames --turntable` with inertia shows the lag and writes identical files
// when run twice.
#include "assets/image_io.hpp"
#include "renderer/uniform_blocks.hpp"
#include "renderer/shader_program.hpp"
#include "tests/cli_runner.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/shell_capture.hpp"
#include "tests/test_files.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

Look teapot(float inertia) {
    Look p;
    p.scene.model = Model::teapot;
    p.motion.inertia = inertia;
    return p;
}

glm::mat4 turned(double radians) {
    return glm::rotate(glm::mat4(1.0f), static_cast<float>(radians), glm::vec3(0.0f, 1.0f, 0.0f));
}

Image render(const Look& p, const glm::mat4& model, const MotionLag& lag, double time = 0.0) {
    RenderTarget target;
    std::string err;
    EXPECT_TRUE(target.create(160, 120, err)) << err;
    Renderer& r = test::renderer();
    r.draw(p, r.default_camera(p, 160.0f / 120.0f), time, target, model, lag);
    return target.read_pixels();
}

std::string bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(Motion, StillModelWithInertiaLooksExactlyRigid) {
    FurDynamics d;
    d.reset(turned(0.4));
    for (int i = 0; i < 12; ++i) d.advance(turned(0.4), 1.0 / 24.0, 120.0f, 6.0f);
    ASSERT_TRUE(d.at_rest());
    EXPECT_EQ(render(teapot(1.0f), turned(0.4), d.lag(), 0.5).rgba, render(teapot(0.0f), turned(0.4), {}, 0.5).rgba);
    // Without wind and gravity inertia alone compiles the bending in: still the same.
    Look calm = teapot(1.0f), rigid = teapot(0.0f);
    calm.motion.wind_strength = rigid.motion.wind_strength = 0.0f;
    calm.motion.gravity = rigid.motion.gravity = 0.0f;
    EXPECT_NE(variant_key(calm), variant_key(rigid));
    EXPECT_EQ(render(calm, turned(0.4), d.lag()).rgba, render(rigid, turned(0.4), {}).rgba);
}

TEST(Motion, TurnLagsAndSettlesBackToTheRigidFrame) {
    const Look lagging = teapot(1.0f), rigid = teapot(0.0f);
    FurDynamics d;
    d.reset(turned(0.0));
    double angle = 0.0;
    for (int i = 0; i < 12; ++i) {  // half a second at 2 rad/s
        angle += 2.0 / 24.0;
        d.advance(turned(angle), 1.0 / 24.0, lagging.motion.stiffness, lagging.motion.damping);
    }
    const Image mid = render(lagging, turned(angle), d.lag());
    const Image still = render(rigid, turned(angle), {});
    size_t changed = 0;
    for (size_t i = 0; i < mid.rgba.size(); i += 4)
        changed += std::abs(mid.rgba[i] - still.rgba[i]) + std::abs(mid.rgba[i + 1] - still.rgba[i + 1]) > 6;
    EXPECT_GT(changed, mid.rgba.size() / 4 / 50) << "the tips must visibly lag during the turn";
    // Stopped: after a few seconds the lag is exactly gone and the frame is the rigid one.
    for (int i = 0; i < 24 * 8 && !d.at_rest(); ++i) d.advance(turned(angle), 1.0 / 24.0, lagging.motion.stiffness, lagging.motion.damping);
    ASSERT_TRUE(d.at_rest());
    EXPECT_EQ(render(lagging, turned(angle), d.lag()).rgba, still.rgba);
}

TEST(Motion, StrandsKeepTheirLengthAndTheOuterSideBendsMore) {
    GpuMesh& mesh = test::renderer().mesh_for(Look{});  // the sphere: every direction from the axis
    const size_t nverts = mesh.mesh().vertices.size();
    for (float spin : {0.02f, 0.08f, 3.0f}) {
        Look p;
        p.motion.wind_strength = 0.0f;
        p.motion.gravity = 0.0f;
        p.motion.inertia = 1.0f;
        // A model turned about y and moved, lagging about y: the lag the renderer
        // writes (lag / length) for a frame that trails by `spin` radians.
        FrameValues frame;
        frame.model_matrix = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 0.0f, 0.0f)) * turned(0.8);
        frame.lag_center = glm::vec3(0.2f, 0.0f, 0.0f);
        CoatValues coat;
        coat.lag_rotation = glm::vec3(0.0f, -spin, 0.0f) / p.coats[0].length;
        const glm::mat4& model = frame.model_matrix;
        const glm::vec3 center = frame.lag_center;
        const int layers = p.view.shells + 1;
        const std::vector<glm::vec4> pos = test::capture_shells(mesh, p, frame, coat);
        ASSERT_FALSE(pos.empty());
        double worst = 0, bend_outer = 0, bend_inner = 0;
        int outer = 0, inner = 0;
        for (size_t v = 0; v < nverts; ++v) {
            double len = 0;
            for (int k = 0; k + 1 < layers; ++k)
                len += glm::length(glm::vec3(pos[(k + 1) * nverts + v] - pos[k * nverts + v]));
            worst = std::max(worst, std::abs(len / p.coats[0].length - 1.0));
            const glm::vec3 root(pos[v]), normal = glm::mat3(model) * mesh.mesh().vertices[v].normal;
            const double bend = glm::length(glm::vec3(pos[p.view.shells * nverts + v]) - root - normal * p.coats[0].length);
            // Far from the axis (the equator) against near it (the poles).
            const float from_axis = std::hypot(root.x - center.x, root.z - center.z);
            if (from_axis > 0.9f) bend_outer += bend, ++outer;
            if (from_axis < 0.3f) bend_inner += bend, ++inner;
        }
        EXPECT_LT(worst, 0.01) << "lag " << spin;
        ASSERT_GT(outer, 0);
        ASSERT_GT(inner, 0);
        // Until the arc's quarter-turn cap evens them out (the strongest lag here).
        if (spin / p.coats[0].length < 1.0f) {
            EXPECT_GT(bend_outer / outer, 2.0 * bend_inner / inner) << "lag " << spin << ": the outer side must lag more";
        }
        EXPECT_GT(bend_outer / outer, 0.1 * p.coats[0].length) << "lag " << spin;
        // Never under the skin: the tip stays on the outer side of the root's tangent plane.
        for (size_t v = 0; v < nverts; ++v) {
            const glm::vec3 root(pos[v]), normal = glm::mat3(model) * mesh.mesh().vertices[v].normal;
            EXPECT_GE(glm::dot(glm::vec3(pos[p.view.shells * nverts + v]) - root, normal), -1e-5f);
        }
    }
}

TEST(Motion, TurntableExportShowsTheLagAndIsDeterministic) {
    const fs::path dir = test::fresh_dir("export-motion");
    auto run = [&](const std::string& name, const std::string& inertia) {
        return test::run_cli({"render", "--size", "96x72", "--model", "teapot", "--frames", "3", "--turntable", "90",
                              "--set", "inertia=" + inertia, "--out", (dir / (name + "-%d.png")).string()});
    };
    for (const auto& [name, inertia] : {std::pair{"a", "1"}, std::pair{"b", "1"}, std::pair{"rigid", "0"}}) {
        test::CliRun r = run(name, inertia);
        ASSERT_EQ(r.rc, 0) << r.err;
    }
    for (int i = 0; i < 3; ++i) {
        const std::string f = "-" + std::to_string(i) + ".png";
        EXPECT_EQ(bytes(dir / ("a" + f)), bytes(dir / ("b" + f))) << "frame " << i << " must be identical run to run";
    }
    // A quarter turn that is not a whole loop starts at rest: frame 0 is the rigid one.
    EXPECT_EQ(bytes(dir / "a-0.png"), bytes(dir / "rigid-0.png"));
    std::string err;
    const auto lag = read_png((dir / "a-2.png").string(), err), still = read_png((dir / "rigid-2.png").string(), err);
    ASSERT_TRUE(lag && still) << err;
    EXPECT_NE(lag->rgba, still->rgba) << "the fur must lag behind the turn";
}
