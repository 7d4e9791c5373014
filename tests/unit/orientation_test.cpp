// orientation_test.cpp: how a model stands (geometry/orientation.hpp): a Z-up file's
// up turns to +y and its front to the camera, model_rotation's yaw turns about the
// up axis, the angles come back from the matrix Shift+drag makes, and the importer
// says which axis a file states (FBX's GlobalSettings, glTF) and none for OBJ. Not
// the pictures (the GL tests render a turned model).
#include "params/param_parse.hpp"
#include "geometry/mesh_worker.hpp"
#include "geometry/orientation.hpp"
#include "tests/fbx_binary.hpp"
#include "tests/gltf_files.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

glm::vec3 turned(const glm::mat4& m, glm::vec3 v) { return glm::vec3(m * glm::vec4(v, 0.0f)); }

void expect_near(glm::vec3 a, glm::vec3 b) {
    EXPECT_LT(glm::length(a - b), 1e-5f) << a.x << "," << a.y << "," << a.z << " vs " << b.x << "," << b.y << "," << b.z;
}

}  // namespace

TEST(Orientation, AZUpModelStandsUpFacingTheCamera) {
    const glm::mat4 m = model_orientation(UpAxis::z, "", glm::vec3(0));
    expect_near(turned(m, {0, 0, 1}), {0, 1, 0});
    expect_near(turned(m, {0, -1, 0}), {0, 0, 1});  // Blender's front (-y) towards +z
    // "file": as the file says, y where it says nothing.
    expect_near(turned(model_orientation(UpAxis::from_file, "z", glm::vec3(0)), {0, 0, 1}), {0, 1, 0});
    expect_near(turned(model_orientation(UpAxis::from_file, "", glm::vec3(0)), {0, 1, 0}), {0, 1, 0});
    expect_near(turned(model_orientation(UpAxis::y, "z", glm::vec3(0)), {0, 1, 0}), {0, 1, 0});
    EXPECT_EQ(resolved_up_axis(UpAxis::from_file, "y"), 'y');
    EXPECT_EQ(resolved_up_axis(UpAxis::from_file, "z"), 'z');
}

TEST(Orientation, YawTurnsAboutTheUpAxisAfterItStandsUp) {
    // A Z-up model turned 90 degrees: up stays up, its front goes from +z to +x.
    const glm::mat4 m = model_orientation(UpAxis::z, "", glm::vec3(90, 0, 0));
    expect_near(turned(m, {0, 0, 1}), {0, 1, 0});
    expect_near(turned(m, {0, -1, 0}), {1, 0, 0});
    // Pitch tips the top towards the camera (+z), roll towards -x.
    expect_near(turned(model_orientation(UpAxis::y, "", glm::vec3(0, 90, 0)), {0, 1, 0}), {0, 0, 1});
    expect_near(turned(model_orientation(UpAxis::y, "", glm::vec3(0, 0, 90)), {0, 1, 0}), {-1, 0, 0});
}

TEST(Orientation, TheAnglesComeBackFromTheMatrix) {
    for (glm::vec3 r : {glm::vec3(0), glm::vec3(30, -20, 10), glm::vec3(-170, 80, 120), glm::vec3(45, 0, -179)}) {
        const glm::vec3 back = rotation_degrees(model_orientation(UpAxis::y, "", r));
        const glm::mat4 a = model_orientation(UpAxis::y, "", r), b = model_orientation(UpAxis::y, "", back);
        for (int c = 0; c < 3; ++c) expect_near(glm::vec3(a[c]), glm::vec3(b[c]));
    }
    // A drag about the world's x after a yaw: the same matrix as the product.
    const glm::mat4 drag = glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(1, 0, 0));
    const glm::mat4 before = model_orientation(UpAxis::y, "", glm::vec3(40, 0, 0));
    const glm::mat4 after = model_orientation(UpAxis::y, "", rotation_degrees(drag * before));
    for (int c = 0; c < 3; ++c) expect_near(glm::vec3(after[c]), glm::vec3((drag * before)[c]));
}

TEST(Orientation, ModelRotationTakesZeroAndTheUpAxisItsNames) {
    Look p;
    EXPECT_TRUE(apply_assignment(p, "model_rotation=0,0,0").ok);
    EXPECT_TRUE(apply_assignment(p, "model_rotation=90,-30,5").ok);
    EXPECT_EQ(p.scene.model_rotation, glm::vec3(90, -30, 5));
    EXPECT_TRUE(apply_assignment(p, "up_axis=z").ok);
    EXPECT_EQ(p.scene.up_axis, UpAxis::z);
    const ParseResult bad = apply_assignment(p, "up_axis=x");
    EXPECT_FALSE(bad.ok);
    EXPECT_NE(bad.error.find("file|y|z"), std::string::npos) << bad.error;
}

TEST(Orientation, TheImporterSaysTheAxisTheFileStates) {
    const fs::path d = test::fresh_dir("orientation");
    auto stated = [&](const std::string& name, const std::string& bytes) {
        test::write_bytes(d / name, bytes);
        std::string error;
        std::optional<Mesh> m = import_mesh(d / name, error);
        EXPECT_TRUE(m) << error;
        return m ? m->up_axis : std::string("failed");
    };
    EXPECT_EQ(stated("z.fbx", test::torus_fbx(12, 6, {0.0}, 2)), "z");
    EXPECT_EQ(stated("y.fbx", test::torus_fbx(12, 6, {0.0}, 1)), "y");
    EXPECT_EQ(stated("none.fbx", test::torus_fbx(12, 6, {0.0})), "y");  // FBX's default, as assimp reads it
    EXPECT_EQ(stated("t.gltf", test::textured_torus_gltf({}, test::GltfContainer::gltf, 12, 6)), "y");
    EXPECT_EQ(stated("t.obj", test::torus_obj(12, 6, true)), "");
    fs::remove_all(d);
}
