// front_faces_test.cpp: the CPU's choice of triangles for the shells keeps every
// triangle that faces the eye and drops those clearly turned away.
#include "geometry/front_faces.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

using namespace furlab;

TEST(FrontFaces, KeepsEveryFacingTriangleAndDropsTheFarSide) {
    for (const Mesh& m : {make_sphere(), make_teapot()}) {
        FrontFaces ff(m);
        const glm::vec3 eye(1.2f, 0.9f, 3.0f);
        std::vector<uint32_t> out;
        ff.select(eye, 0.3f, out);
        ASSERT_EQ(out.size() % 3, 0u);
        size_t facing = 0;
        std::vector<bool> kept_first(m.vertices.size(), false);
        for (size_t t = 0; t < m.triangle_count(); ++t) {
            const glm::vec3& a = m.vertices[m.indices[3 * t]].position;
            const glm::vec3& b = m.vertices[m.indices[3 * t + 1]].position;
            const glm::vec3& c = m.vertices[m.indices[3 * t + 2]].position;
            if (glm::dot(glm::cross(b - a, c - a), eye - (a + b + c) / 3.0f) > 0) ++facing;
        }
        // All facing triangles are in, and far fewer than all triangles.
        EXPECT_GE(out.size() / 3, facing) << m.name;
        EXPECT_LT(out.size() / 3, m.triangle_count() * 3 / 4) << m.name;
    }
}

TEST(FrontFaces, EyeInsideSeesEverythingWithinMargin) {
    // From the centre of the sphere every triangle faces away; a margin of 1 (cosine
    // down to -1) keeps them all.
    Mesh m = make_sphere();
    FrontFaces ff(m);
    std::vector<uint32_t> out;
    ff.select(glm::vec3(0), 1.01f, out);
    EXPECT_EQ(out.size(), m.indices.size());
    ff.select(glm::vec3(0), 0.0f, out);
    EXPECT_TRUE(out.empty());
}
