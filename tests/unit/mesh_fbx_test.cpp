// mesh_fbx_test.cpp: FBX, binary and ASCII. Binary FBX 7400 (what Blender writes)
// comes from tests/fbx_binary.hpp; ASCII FBX from assimp's own exporter, fed a torus
// the test generates with a second node that draws it again elsewhere. Either way the
// importer must merge both copies through their transforms, triangulate them, and
// keep the torus's UVs; a truncated file is one line. No FBX file is shipped.
#include "geometry/mesh_worker.hpp"
#include "tests/fbx_binary.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
    static const fs::path d = test::fresh_dir("mesh-fbx");
    return d;
}

// The generated torus exported by assimp to `format` ("fbxa": ASCII) with a second
// node that draws the same mesh 3 units along x.
fs::path export_torus(const std::string& format, const std::string& name) {
    const fs::path obj = dir() / "torus.obj";
    test::write_bytes(obj, test::torus_obj(24, 12, true));
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(obj.string(), aiProcess_Triangulate);
    EXPECT_TRUE(scene) << importer.GetErrorString();
    if (!scene) return {};
    aiScene* s = importer.GetOrphanedScene();
    // A second child of the root, with its own transform, using the torus's mesh.
    aiNode* root = s->mRootNode;
    aiNode* first = root->mNumChildren ? root->mChildren[0] : root;
    auto* copy = new aiNode("torus_copy");
    copy->mParent = root;
    copy->mNumMeshes = 1;
    copy->mMeshes = new unsigned[1]{first->mNumMeshes ? first->mMeshes[0] : 0u};
    aiMatrix4x4::Translation(aiVector3D(3, 0, 0), copy->mTransformation);
    auto** children = new aiNode*[root->mNumChildren + 1];
    std::copy(root->mChildren, root->mChildren + root->mNumChildren, children);
    children[root->mNumChildren] = copy;
    delete[] root->mChildren;
    root->mChildren = children;
    ++root->mNumChildren;
    const fs::path out = dir() / name;
    Assimp::Exporter exporter;
    EXPECT_EQ(exporter.Export(s, format, out.string()), AI_SUCCESS) << exporter.GetErrorString();
    delete s;
    return out;
}

std::string head(const fs::path& f, size_t n) {
    std::ifstream in(f, std::ios::binary);
    std::string s(n, '\0');
    in.read(s.data(), static_cast<std::streamsize>(n));
    return s;
}

void expect_two_tori(const fs::path& fbx) {
    std::string error;
    std::optional<Mesh> m = import_mesh(fbx, error);
    ASSERT_TRUE(m) << error;
    EXPECT_EQ(m->triangle_count(), 2u * 2u * 24u * 12u);  // two copies of 24 x 12 quads
    // Both copies, side by side: the merged mesh is about 2.4 + 3 wide and 2.4 deep
    // before scaling to radius 1, so its x extent is well over twice its z extent.
    Bounds b = m->bounds();
    glm::vec3 size = b.max - b.min;
    EXPECT_GT(size.x, 2.0f * size.z);
    // The torus's UVs came through: s and t span [0, 1].
    float smin = 1, smax = 0;
    for (const Vertex& v : m->vertices) smin = std::min(smin, v.uv.x), smax = std::max(smax, v.uv.x);
    EXPECT_NEAR(smin, 0.0f, 1e-4f);
    EXPECT_NEAR(smax, 1.0f, 1e-4f);
}

}  // namespace

TEST(MeshFbx, BinaryFbx7400WithTwoModelsImportsBothCopiesWithUvs) {
    const fs::path f = dir() / "tori.fbx";
    test::write_bytes(f, test::torus_fbx(24, 12, {0.0, 3.0}));
    expect_two_tori(f);
}

TEST(MeshFbx, AsciiFbxFromAssimpsExporterImportsToo) {
    fs::path f = export_torus("fbxa", "tori-ascii.fbx");
    ASSERT_FALSE(f.empty());
    EXPECT_NE(head(f, 200).find("FBX"), std::string::npos);
    expect_two_tori(f);
}

TEST(MeshFbx, TruncatedFbxIsOneLineNamingTheFile) {
    const std::string whole = test::torus_fbx(24, 12, {0.0});
    for (size_t keep : {whole.size() / 3, whole.size() - 20}) {
        const fs::path cut = dir() / ("cut-" + std::to_string(keep) + ".fbx");
        test::write_bytes(cut, whole.substr(0, keep));
        std::string error;
        EXPECT_FALSE(import_mesh(cut, error)) << keep;
        EXPECT_EQ(error.rfind(cut.string() + ": ", 0), 0u) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
}
