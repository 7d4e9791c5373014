// skin_gltest.cpp: a skinned model drawn through the real pipeline (renderer_skin.cpp,
// shaders/skin.vert): the GPU's pose, read back from the transform-feedback buffer,
// lies on the CPU's skinned surface within 1e-4 with unit normals (so every strand,
// offset along them, keeps its length) at every frame of the clip; the fur follows the
// bend in the pixels; frames are deterministic; and the real files of Debian's
// assimp-testmodels that have skins and clips load and move.
#include "renderer/renderer.hpp"
#include "tests/gl/gl_images.hpp"
#include "tests/skinned_gltf.hpp"
#include "tests/test_files.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <filesystem>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

const fs::path& cylinder_file() {
    static const fs::path f = [] {
        const fs::path d = test::fresh_dir("skin-gl");
        test::write_bytes(d / "cylinder.gltf", test::bending_cylinder_gltf());
        return d / "cylinder.gltf";
    }();
    return f;
}

Look cylinder_look(int clip) {
    Look p = test::seed_lit();
    p.scene.model = Model::file;
    p.scene.model_path = cylinder_file().string();
    p.scene.animation = clip;
    p.motion.wind_strength = 0;
    return p;
}

// The mean x of the pixels that are not the background, in pixels.
double mean_x(const Image& img) {
    double sum = 0, n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = &img.rgba[4 * (static_cast<size_t>(y) * img.width + x)];
            if (std::abs(p[0] - 26) + std::abs(p[1] - 26) + std::abs(p[2] - 31) > 12) {
                sum += x;
                ++n;
            }
        }
    return n > 0 ? sum / n : 0;
}

}  // namespace

TEST(Skin, TheGpuPoseLiesOnTheSkinnedSurfaceWithUnitNormalsAtEveryFrame) {
    const Look p = cylinder_look(0);
    ASSERT_EQ(test::assets().prepare(p), "");
    Renderer& r = test::renderer();
    const Mesh& mesh = r.cpu_mesh_for(p);
    ASSERT_FALSE(mesh.skeleton.empty());
    std::vector<glm::mat4> m;
    for (int frame = 0; frame <= 24; ++frame) {
        const double t = frame / 12.0;  // 0..2 s, the whole clip
        const std::vector<Vertex>* posed = r.posed_vertices(p, t);
        ASSERT_TRUE(posed) << t;
        ASSERT_EQ(posed->size(), mesh.vertices.size());
        pose(mesh.skeleton, 0, clip_time(mesh.skeleton.clips[0], t, true), m);
        float worst = 0, worst_normal = 0;
        for (size_t i = 0; i < posed->size(); ++i) {
            worst = std::max(worst, glm::length((*posed)[i].position - skinned(mesh.skin[i], m, mesh.vertices[i].position)));
            worst_normal = std::max(worst_normal, std::abs(glm::length((*posed)[i].normal) - 1.0f));
            ASSERT_EQ((*posed)[i].uv, mesh.vertices[i].uv);
        }
        EXPECT_LT(worst, 1e-4f) << "at " << t << " s";
        EXPECT_LT(worst_normal, 1e-2f) << "strand length (along the unit normal) at " << t << " s";
    }
    // No clip: the bind pose, nothing read back.
    EXPECT_EQ(r.posed_vertices(cylinder_look(-1), 1.0), nullptr);
}

TEST(Skin, TheFurFollowsTheBendAndFramesAreDeterministic) {
    const int w = 200, h = 150;
    const Look still = cylinder_look(-1), clip = cylinder_look(0);
    const Camera cam = test::default_camera(still, w, h);
    const Image rest = test::render_image(still, cam, w, h, 1.0);
    const Image bent = test::render_image(clip, cam, w, h, 1.0);
    const Image start = test::render_image(clip, cam, w, h, 0.0);
    const Image again = test::render_image(clip, cam, w, h, 1.0);
    // At 1 s the top is turned towards -x: the fur's mass moves left on screen (the
    // default camera looks from +z, a little from +x).
    EXPECT_LT(mean_x(bent), mean_x(rest) - 8.0) << mean_x(bent) << " vs " << mean_x(rest);
    // At 0 s the clip's keys are the bind pose.
    EXPECT_LT(test::mean_abs_diff(start, rest), 0.5);
    EXPECT_EQ(again.rgba, bent.rgba) << "the same clip time draws the same bytes";
}

// The skinned and animated models of Debian's assimp-testmodels (platform-notes.md):
// each loads with its clips, and its fur moves between two times of its first clip.
TEST(Skin, AssimpsAnimatedTestModelsLoadAndMove) {
    const fs::path root = "/usr/share/assimp/models";
    if (!fs::exists(root)) GTEST_SKIP() << "assimp-testmodels is not installed (scripts/install-deps installs it)";
    for (const char* f : {"FBX/animation_with_skeleton.fbx", "FBX/huesitos.fbx", "glTF2/simple_skin/simple_skin.gltf",
                          "Collada/box_nested_animation.dae"}) {
        Look p = test::seed_lit();
        p.scene.model = Model::file;
        p.scene.model_path = (root / f).string();
        p.scene.animation = 0;
        p.view.shells = 8;
        ASSERT_EQ(test::assets().prepare(p), "") << f;
        const Mesh& mesh = test::renderer().cpu_mesh_for(p);
        ASSERT_FALSE(mesh.skeleton.clips.empty()) << f;
        const Camera cam = test::default_camera(p, 160, 120);
        const double half = mesh.skeleton.clips[0].duration / 2;
        const Image a = test::render_image(p, cam, 160, 120, 0.0);
        const Image b = test::render_image(p, cam, 160, 120, half);
        EXPECT_GT(test::mean_abs_diff(a, b), 0.3) << f << " does not move between 0 s and " << half << " s";
    }
}

// The fur's inertia on a moving skin: each root's drag is where the clip had it a
// moment ago (damping / stiffness) less where it is, so while the tip swings its roots
// trail most, the foot's not at all; no inertia, no drag; and the frame with the drag
// differs from the one without, the same bytes each time it is drawn.
TEST(Skin, TheFurOfASwingingPartTrailsMoreAndDeterministically) {
    Look p = cylinder_look(0);
    p.motion.inertia = 1.0f;
    ASSERT_EQ(test::assets().prepare(p), "");
    Renderer& r = test::renderer();
    const Mesh& mesh = r.cpu_mesh_for(p);
    const std::vector<glm::vec3>* drags = nullptr;
    ASSERT_TRUE(r.posed_vertices(p, 0.5, &drags));
    ASSERT_TRUE(drags);
    float top = -1e9f, bottom = 1e9f;
    for (const Vertex& v : mesh.vertices) top = std::max(top, v.position.y), bottom = std::min(bottom, v.position.y);
    double tip = 0, middle = 0, foot = 0;
    int n_tip = 0, n_middle = 0, n_foot = 0;
    for (size_t i = 0; i < drags->size(); ++i) {
        const float h = (mesh.vertices[i].position.y - bottom) / (top - bottom);
        const double d = glm::length((*drags)[i]);
        if (h > 0.95f) tip += d, ++n_tip;
        else if (h > 0.6f && h < 0.7f) middle += d, ++n_middle;
        else if (h < 0.3f) foot += d, ++n_foot;
    }
    tip /= n_tip, middle /= n_middle, foot /= n_foot;
    EXPECT_GT(tip, 1.5 * middle) << tip << " vs " << middle;
    EXPECT_GT(middle, 1e-3);
    EXPECT_LT(foot, 1e-6) << "the foot does not move";
    // The drag is the pose 0.05 s ago (damping 6 / stiffness 120) less the pose now.
    std::vector<glm::mat4> now, before;
    pose(mesh.skeleton, 0, 0.5, now);
    pose(mesh.skeleton, 0, 0.5 - p.motion.damping / p.motion.stiffness, before);
    for (size_t i = 0; i < drags->size(); i += 7) {
        const glm::vec3 want = skinned(mesh.skin[i], before, mesh.vertices[i].position) -
                               skinned(mesh.skin[i], now, mesh.vertices[i].position);
        ASSERT_LT(glm::length((*drags)[i] - want), 1e-4f) << i;
    }
    Look still_fur = p;
    still_fur.motion.inertia = 0.0f;
    ASSERT_TRUE(r.posed_vertices(still_fur, 0.5, &drags));
    for (const glm::vec3& d : *drags) ASSERT_EQ(d, glm::vec3(0.0f));
    const int w = 200, h = 150;
    const Camera cam = test::default_camera(p, w, h);
    const Image lagging = test::render_image(p, cam, w, h, 0.5), rigid = test::render_image(still_fur, cam, w, h, 0.5);
    const Image again = test::render_image(p, cam, w, h, 0.5);
    EXPECT_GT(test::mean_abs_diff(lagging, rigid), 0.3);
    EXPECT_EQ(lagging.rgba, again.rgba);
}
