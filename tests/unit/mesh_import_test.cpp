// mesh_import_test.cpp: the importer on files the test writes: every format it
// generates loads into a well-formed, centred, radius-1 mesh (quads and n-gons
// triangulated, node transforms applied, normals and tangents sound, UV-less models
// given automatic UVs), and every class of bad file is one line naming the file.
#include "geometry/mesh_worker.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
    static const fs::path d = test::fresh_dir("mesh-import");
    return d;
}

Mesh load_ok(const std::string& name, const std::string& bytes) {
    const fs::path f = dir() / name;
    test::write_bytes(f, bytes);
    std::string error;
    std::optional<Mesh> m = import_mesh(f, error);
    EXPECT_TRUE(m) << error;
    return m ? *m : Mesh{};
}

void expect_prepared(const Mesh& m) {
    ASSERT_FALSE(m.indices.empty());
    float radius = 0;
    const glm::vec3 c = m.bounds().center();
    EXPECT_LT(glm::length(c), 1e-4f);
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
    for (const Vertex& v : m.vertices) {
        radius = std::max(radius, glm::length(v.position - c));
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-4f);
        EXPECT_NEAR(glm::dot(v.normal, glm::vec3(v.tangent)), 0.0f, 1e-4f);
        EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
        EXPECT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y));
    }
    EXPECT_NEAR(radius, 1.0f, 1e-4f);
}

// The error for a bad file: one line, "FILE: ...", containing `what`.
void expect_bad(const std::string& name, const std::string& bytes, const std::string& what = "") {
    const fs::path f = dir() / name;
    test::write_bytes(f, bytes);
    std::string error;
    EXPECT_FALSE(import_mesh(f, error)) << name;
    EXPECT_EQ(error.rfind(f.string() + ": ", 0), 0u) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    EXPECT_NE(error.find(what), std::string::npos) << error;
}

}  // namespace

TEST(MeshImport, QuadTorusObjIsTriangulatedWithItsUvs) {
    Mesh m = load_ok("torus.obj", test::torus_obj(24, 12, true));
    EXPECT_EQ(m.triangle_count(), 24u * 12u * 2u);
    expect_prepared(m);
    // Outward normals: on the torus's outer equator, pointing away from the axis.
    for (const Vertex& v : m.vertices) {
        if (std::abs(v.position.y) < 1e-3f && glm::length(glm::vec2(v.position.x, v.position.z)) > 0.99f) {
            EXPECT_GT(glm::dot(v.normal, glm::normalize(glm::vec3(v.position.x, 0, v.position.z))), 0.9f);
        }
    }
}

TEST(MeshImport, CubeOfQuadsAndHexagonNgon) {
    Mesh cube = load_ok("cube.obj", test::cube_obj());
    EXPECT_EQ(cube.triangle_count(), 12u);
    expect_prepared(cube);
    Mesh hex = load_ok("hexagon.obj", test::hexagon_obj());
    EXPECT_EQ(hex.triangle_count(), 4u);
}

TEST(MeshImport, UvLessModelsGetAutomaticUvsAtTheSpheresRate) {
    Mesh m = load_ok("bare-torus.obj", test::torus_obj(48, 24, false));
    expect_prepared(m);
    // Box projection: the UV changes at 1/(2 pi) (s) and 1/pi (t) per unit of the
    // chart's plane, the sphere's rate. Along the surface that is the sphere's rate
    // where it faces the chart's axis and no less than cos(54.7 deg) = 1/sqrt(3) of it
    // where it is most tilted: strands of the sphere's size, up to 1.73x larger.
    double sum = 0;
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const Vertex& a = m.vertices[m.indices[3 * t]];
        const Vertex& b = m.vertices[m.indices[3 * t + 1]];
        const float duv = glm::length((b.uv - a.uv) * glm::vec2(2 * std::numbers::pi, std::numbers::pi));
        const float ratio = duv / glm::length(b.position - a.position);
        EXPECT_LE(ratio, 1.0001f);
        EXPECT_GE(ratio, 0.57f);
        sum += ratio;
    }
    std::printf("automatic UVs on the torus: mean UV rate %.3f of the sphere's\n", sum / m.triangle_count());
}

TEST(MeshImport, PolesAndMixedTrianglesAndQuads) {
    Mesh m = load_ok("blob.obj", test::blob_obj(32, 16));
    EXPECT_EQ(m.triangle_count(), 2u * 32u * 15u);
    expect_prepared(m);
}

TEST(MeshImport, PositionsOnlyBinaryPlyStlGltfGlbAndColladaWithNodeTransforms) {
    expect_prepared(load_ok("tetra.ply", test::tetra_ply()));
    expect_prepared(load_ok("tetra.stl", test::tetra_stl()));
    // The node's translation moves the triangle; centring brings it back.
    Mesh tri = load_ok("triangle.gltf", test::triangle_gltf());
    EXPECT_EQ(tri.triangle_count(), 1u);
    expect_prepared(tri);
    Mesh glb = load_ok("triangle.glb", test::triangle_glb());
    EXPECT_EQ(glb.triangle_count(), 1u);
    expect_prepared(glb);
    Mesh dae = load_ok("tetra.dae", test::tetra_dae());
    EXPECT_EQ(dae.triangle_count(), 4u);
    expect_prepared(dae);
}

// Coordinates near float's limit are a model like any other: they overflowed a float
// length and were called "zero area".
TEST(MeshImport, CoordinatesNearFloatsLimitAreScaledLikeAnyOther) {
    Mesh m = load_ok("huge.obj", "v 1e38 0 0\nv -1e38 0 0\nv 0 3e38 0\nf 1 2 3\n");
    EXPECT_EQ(m.triangle_count(), 1u);
    for (const Vertex& v : m.vertices) EXPECT_LE(glm::length(v.position), 1.0001f);
}

TEST(MeshImport, BadFilesAreOneLineNamingTheFile) {
    expect_bad("empty.obj", "", "is empty");
    expect_bad("truncated.ply", test::tetra_ply(20));
    std::mt19937 rng(13);
    std::string noise(4096, '\0');
    for (char& c : noise) c = static_cast<char>(rng());
    expect_bad("random.ply", noise);
    expect_bad("random.glb", noise);
    expect_bad("random.obj", noise);
    expect_bad("out-of-range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    expect_bad("nan.ply", test::tetra_ply(0, true), "not finite");
    expect_bad("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    expect_bad("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "no surface to grow fur on");
    expect_bad("one-point.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n", "every point of its faces is the same point");
    expect_bad("json.obj", "{\"format\": \"furlab-preset\", \"version\": 1}\n");
    expect_bad("missing-buffer.gltf", test::triangle_gltf("gone.bin"));
    std::string error;
    EXPECT_FALSE(import_mesh(dir() / "absent.obj", error));
    EXPECT_FALSE(import_mesh(dir(), error));
    EXPECT_NE(error.find("directory"), std::string::npos) << error;
}

// The progress plumbing (the editor imports on a worker with a progress bar and
// Cancel): reports rise from 0 to 1; a false from the callback stops the import with
// "FILE: cancelled" and no mesh, wherever it comes, and nothing crashes.
TEST(MeshImport, ProgressRisesToOneAndFalseCancels) {
    const fs::path f = dir() / "progress-torus.obj";
    test::write_bytes(f, test::torus_obj(96, 48, true));
    std::vector<float> seen;
    std::string error;
    std::optional<Mesh> m = import_mesh(f, error, [&](float p) {
        seen.push_back(p);
        return true;
    });
    ASSERT_TRUE(m) << error;
    ASSERT_GE(seen.size(), 3u);
    EXPECT_EQ(seen.front(), 0.0f);
    EXPECT_EQ(seen.back(), 1.0f);
    for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]) << "report " << i;
    // Cancelled at the first report, at the first past 0 (inside the reading), and at
    // the last (1): nullopt, the one line, every time. Chosen by the fraction, not by
    // the report's number: how many reports an import makes depends on how the
    // worker's records meet the parent's reads (the sanitizer build under load once
    // made fewer than the run before, and the cancel "at the last" never came).
    const std::function<bool(float)> go_on[] = {[](float) { return false; }, [](float p) { return p <= 0.0f; },
                                                [](float p) { return p < 1.0f; }};
    for (size_t at = 0; at < 3; ++at) {
        size_t after = 0;
        bool stopped = false;
        error.clear();
        std::optional<Mesh> c = import_mesh(f, error, [&](float p) {
            if (stopped) ++after;
            stopped = stopped || !go_on[at](p);
            return !stopped;
        });
        EXPECT_FALSE(c) << "cancel " << at;
        EXPECT_EQ(error, f.string() + ": cancelled") << "cancel " << at;
        EXPECT_EQ(after, 0u) << "asked again after the cancel";
    }
    // Without a callback the old signature still imports.
    EXPECT_TRUE(import_mesh(f, error));
}
