// skeleton_test.cpp: a skinned, animated file through the import worker (geometry/skeleton*.cpp):
// its joints, weights and clip arrive whole over the wire, the pose bends it as its
// keys say, the frame holds the whole clip, and every class of bad skin is one line
// naming the file. The wire refuses a skeleton that does not fit its mesh.
#include "geometry/mesh_worker.hpp"
#include "geometry/skeleton_wire.hpp"
#include "tests/gltf_files.hpp"
#include "tests/skinned_gltf.hpp"
#include "tests/test_files.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
    static const fs::path d = test::fresh_dir("skeleton");
    return d;
}

std::optional<Mesh> load(const std::string& name, const std::string& bytes, std::string& error,
                         std::vector<std::string>* warnings = nullptr) {
    const fs::path f = dir() / name;
    test::write_bytes(f, bytes);
    ImportDetails details;
    std::optional<Mesh> m = import_mesh(f, error, {}, &details);
    if (warnings) *warnings = details.warnings;
    return m;
}

Mesh cylinder() {
    std::string error;
    std::optional<Mesh> m = load("cylinder.gltf", test::bending_cylinder_gltf(), error);
    EXPECT_TRUE(m) << error;
    return m ? *m : Mesh{};
}

}  // namespace

TEST(Skeleton, ASkinnedFileArrivesWithItsJointsWeightsAndClip) {
    const Mesh m = cylinder();
    ASSERT_EQ(m.skeleton.joints.size(), 2u);
    EXPECT_EQ(m.skeleton.joints[0].name, "root");
    EXPECT_EQ(m.skeleton.joints[1].name, "tip");
    ASSERT_EQ(m.skeleton.clips.size(), 1u);
    EXPECT_EQ(m.skeleton.clips[0].name, "bend");
    EXPECT_DOUBLE_EQ(m.skeleton.clips[0].duration, 2.0);
    EXPECT_EQ(m.skeleton.find_clip("bend"), 0);
    EXPECT_EQ(m.skeleton.find_clip("0"), 0);
    EXPECT_EQ(m.skeleton.find_clip("1"), -1);
    ASSERT_EQ(m.skin.size(), m.vertices.size());
    for (const VertexSkin& s : m.skin)
        EXPECT_NEAR(s.weight[0] + s.weight[1] + s.weight[2] + s.weight[3], 1.0f, 1e-5f);
}

TEST(Skeleton, ThePoseBendsTheTipAndTheFrameHoldsTheWholeClip) {
    const Mesh m = cylinder();
    std::vector<glm::mat4> rest, bent;
    pose(m.skeleton, 0, 0.0, rest);
    pose(m.skeleton, 0, 1.0, bent);
    // At 0 s the clip's keys are the bind pose: nothing moves.
    for (size_t i = 0; i < m.vertices.size(); ++i)
        EXPECT_LT(glm::length(skinned(m.skin[i], rest, m.vertices[i].position) - m.vertices[i].position), 1e-5f);
    // At 1 s the top is turned 90 degrees towards -x: the highest vertex now lies far to
    // -x of the foot, at about the height of the joint; the foot stays.
    size_t top = 0, foot = 0;
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        if (m.vertices[i].position.y > m.vertices[top].position.y) top = i;
        if (m.vertices[i].position.y < m.vertices[foot].position.y) foot = i;
    }
    const glm::vec3 t0 = m.vertices[top].position, t1 = skinned(m.skin[top], bent, t0);
    const glm::vec3 f0 = m.vertices[foot].position, f1 = skinned(m.skin[foot], bent, f0);
    EXPECT_LT(glm::length(f1 - f0), 1e-5f);
    const float joint_y = f0.y + (t0.y - f0.y) / 2;
    EXPECT_LT(t1.x, t0.x - 0.6f * (t0.y - joint_y)) << "the tip swings towards -x";
    EXPECT_NEAR(t1.y, joint_y, 0.25f * (t0.y - f0.y));
    // Framed over the clip: every pose at 30 a second lies inside the unit ball, and
    // some pose reaches its edge.
    float farthest = 0.0f;
    std::vector<glm::mat4> at;
    for (int s = 0; s <= 60; ++s) {
        pose(m.skeleton, 0, clip_time(m.skeleton.clips[0], s / 30.0, true), at);
        for (size_t i = 0; i < m.vertices.size(); ++i)
            farthest = std::max(farthest, glm::length(skinned(m.skin[i], at, m.vertices[i].position)));
    }
    EXPECT_LE(farthest, 1.0f + 1e-4f);
    EXPECT_GT(farthest, 0.95f);
    EXPECT_DOUBLE_EQ(clip_time(m.skeleton.clips[0], 2.5, true), 0.5);
    EXPECT_DOUBLE_EQ(clip_time(m.skeleton.clips[0], 2.5, false), 2.0);
}

TEST(Skeleton, EveryBadSkinIsOneLineNamingTheFile) {
    struct Case {
        const char* name;
        test::SkinFlaws flaw;
        const char* says;
    };
    const Case cases[] = {
        {"zero-weights.gltf", {.zero_weights = true}, "weights summing to 0"},
        // assimp drops a joint index past the skin's joints: its vertex is then held by none.
        {"joint-range.gltf", {.joint_out_of_range = true}, "vertex 20 of mesh"},
        {"nan-matrix.gltf", {.nan_matrix = true}, "not finite"},
        {"ten-thousand.gltf", {.extra_joints = 9998}, "10000 joints; furlab skins at most 1024"},
        {"zero-length.gltf", {.zero_length = true}, "length of 0"},
        {"out-of-order.gltf", {.keys_out_of_order = true}, "out of order"},
    };
    for (const Case& c : cases) {
        std::string error;
        std::optional<Mesh> m = load(c.name, test::bending_cylinder_gltf(c.flaw), error);
        EXPECT_FALSE(m) << c.name << " loaded";
        const std::string file = (dir() / c.name).string();
        EXPECT_EQ(error.rfind(file + ": ", 0), 0u) << error;
        EXPECT_NE(error.find(c.says), std::string::npos) << c.name << ": " << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
}

TEST(Skeleton, TheWireRefusesASkeletonThatDoesNotFitItsMesh) {
    Mesh m = cylinder();
    const std::string bytes = wire::skeleton_bytes(m);
    ASSERT_FALSE(bytes.empty());
    Mesh back = m;
    std::string error;
    ASSERT_TRUE(wire::read_skeleton(bytes, back, error)) << error;
    EXPECT_EQ(back.skeleton.joints.size(), 2u);
    EXPECT_EQ(back.skeleton.clips[0].channels.size(), m.skeleton.clips[0].channels.size());
    EXPECT_EQ(0, std::memcmp(back.skin.data(), m.skin.data(), m.skin.size() * sizeof(VertexSkin)));
    // Cut short anywhere, it is refused, never read past.
    for (size_t cut : {size_t{1}, size_t{64}, bytes.size() / 2, bytes.size() - 1})
        EXPECT_FALSE(wire::read_skeleton(std::string_view(bytes).substr(0, cut), back, error)) << cut;
    // A joint index past the joints, in the skin's bytes at the end.
    std::string bad = bytes;
    const size_t skin_at = bad.size() - m.skin.size() * sizeof(VertexSkin);
    const uint16_t past = 9;
    std::memcpy(bad.data() + skin_at, &past, sizeof past);
    EXPECT_FALSE(wire::read_skeleton(bad, back, error));
    EXPECT_NE(error.find("names joint 9"), std::string::npos) << error;
    // For a mesh of other vertices.
    Mesh other = m;
    other.vertices.pop_back();
    EXPECT_FALSE(wire::read_skeleton(bytes, other, error));
}

TEST(Skeleton, AStillSceneHasNoSkeleton) {
    // No joints and no clips: its nodes are baked into the vertices, as before skeletons.
    std::string error;
    std::optional<Mesh> m = load("still.gltf", test::textured_torus_gltf({"t.png", ""}, test::GltfContainer::gltf), error);
    ASSERT_TRUE(m) << error;
    EXPECT_TRUE(m->skeleton.empty());
    EXPECT_TRUE(m->skin.empty());
    EXPECT_TRUE(wire::skeleton_bytes(*m).empty());
}
