// scene_gltest.cpp: how the model stands and where the light is, in real frames. A
// teapot written Z-up (as Blender's STL and PLY exports are) and read with up_axis z
// draws as the Y-up one does, and lies on its side without it; model_rotation's yaw
// turns it; a camera zoomed in far past its framing does not clip the model (the
// near plane follows the camera); with light_follows_camera the side in view is lit
// from any side, without it the far side is dark. Not the editor's handles (the
// window tests drag them).
#include "assets/image_io.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_images.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

Look still() {
    Look p;
    p.motion.wind_strength = 0;
    p.motion.gravity = 0;
    return p;
}

// The built-in teapot as an OBJ, each point (x, y, z) written as `map` says.
template <class Map>
std::string teapot_obj(Map map) {
    const Mesh m = make_teapot(6);
    std::string out;
    char line[128];
    // With its UVs: without, the automatic ones are projected along the file's axes,
    // and the two files would grow different patterns on the same shape.
    for (const Vertex& v : m.vertices) {
        const glm::vec3 p = map(v.position);
        std::snprintf(line, sizeof line, "v %.7g %.7g %.7g\nvt %.7g %.7g\n", p.x, p.y, p.z, v.uv.x, v.uv.y);
        out += line;
    }
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        const unsigned a = m.indices[i] + 1, b = m.indices[i + 1] + 1, c = m.indices[i + 2] + 1;
        std::snprintf(line, sizeof line, "f %u/%u %u/%u %u/%u\n", a, a, b, b, c, c);
        out += line;
    }
    return out;
}

double mean_brightness(const Image& img) {
    double sum = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) sum += img.rgba[i] + img.rgba[i + 1] + img.rgba[i + 2];
    return sum / (3.0 * static_cast<double>(img.rgba.size() / 4));
}

}  // namespace

TEST(Scene, AZUpModelStandsUpWithUpAxisZ) {
    const fs::path d = test::fresh_dir("scene-up");
    test::write_bytes(d / "y-up.obj", teapot_obj([](glm::vec3 p) { return p; }));
    // Z-up: the Y-up teapot's up (+y) written as +z, its front (+z) as -y.
    test::write_bytes(d / "z-up.obj", teapot_obj([](glm::vec3 p) { return glm::vec3(p.x, -p.z, p.y); }));
    Look y = still();
    y.scene.model = Model::file;
    y.scene.model_path = (d / "y-up.obj").string();
    Look z = y, z_stood = y;
    z.scene.model_path = z_stood.scene.model_path = (d / "z-up.obj").string();
    z_stood.scene.up_axis = UpAxis::z;
    const int w = 200, h = 150;
    const Camera cam = test::default_camera(y, w, h);
    const Image upright = test::render_image(y, cam, w, h);
    const Image stood = test::render_image(z_stood, test::default_camera(z_stood, w, h), w, h);
    const Image lying = test::render_image(z, test::default_camera(z, w, h), w, h);
    const double same = test::mean_abs_diff(upright, stood), other = test::mean_abs_diff(upright, lying);
    std::cout << "[ measured ] the Z-up teapot stood up differs by " << same << " from the Y-up one, lying by "
              << other << "\n";
    EXPECT_LT(same, 0.5);
    EXPECT_GT(other, 5 * same + 2.0);
    // A yaw of 180 turns its spout to the other side: a different picture.
    Look turned = z_stood;
    turned.scene.model_rotation = glm::vec3(180, 0, 0);
    EXPECT_GT(test::mean_abs_diff(stood, test::render_image(turned, test::default_camera(turned, w, h), w, h)), 2.0);
    fs::remove_all(d);
}

TEST(Scene, AZoomedInCameraDoesNotClipTheModel) {
    const Look p = still();
    const int w = 160, h = 120;
    Camera close = test::default_camera(p, w, h);
    close.distance = 1.5f;  // the framing's near plane was at about 1: past the front of the sphere
    const Image img = test::render_image(p, close, w, h);
    // The middle of the picture is fur, not the background seen through a hole.
    const size_t mid = (static_cast<size_t>(h / 2) * w + w / 2) * 4;
    const int bg = static_cast<int>(std::lround(p.scene.background.r * 255));
    EXPECT_GT(std::abs(static_cast<int>(img.rgba[mid]) - bg), 10) << "the near plane clipped the sphere";
}

TEST(Scene, ALightThatFollowsTheCameraLightsTheSideInView) {
    Look p = still();
    p.scene.light_dir = glm::vec3(0, 0, 1);
    const int w = 160, h = 120;
    const Camera front = test::default_camera(p, w, h);
    Camera back = front;
    back.yaw += std::numbers::pi_v<float>;
    const double fixed_front = mean_brightness(test::render_image(p, front, w, h));
    const double fixed_back = mean_brightness(test::render_image(p, back, w, h));
    p.scene.light_follows_camera = true;
    const double follow_front = mean_brightness(test::render_image(p, front, w, h));
    const double follow_back = mean_brightness(test::render_image(p, back, w, h));
    std::cout << "[ measured ] mean brightness, world light: front " << fixed_front << ", back " << fixed_back
              << "; following: front " << follow_front << ", back " << follow_back << "\n";
    EXPECT_LT(fixed_back, 0.8 * fixed_front) << "a world light from +z leaves the back dark";
    EXPECT_NEAR(follow_back, follow_front, 0.05 * follow_front) << "a following light lights what is in view";
}
