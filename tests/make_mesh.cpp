// make_mesh.cpp: writes the tests' generated meshes to a file, for pictures and for
// timing big models by hand (the repository ships no third-party models):
//   furlab_make_mesh torus SEG RING [uvs] OUT.obj
//   furlab_make_mesh blob SEG RING OUT.obj      (2 * SEG * (RING - 1) triangles)
//   furlab_make_mesh skinned SEG RING JOINTS OUT.gltf  (a cylinder curling on a chain
//                                                      of JOINTS, 2 * SEG * RING triangles)
// Not a test itself; the tests call the same generators (tests/mesh_files.hpp).
#include "tests/mesh_files.hpp"
#include "tests/skinned_gltf.hpp"

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    if (argc < 5) {
        std::fprintf(stderr, "usage: furlab_make_mesh torus|blob SEG RING [uvs] OUT.obj\n"
                             "       furlab_make_mesh skinned SEG RING JOINTS OUT.gltf\n");
        return 2;
    }
    const std::string kind = argv[1], out = argv[argc - 1];
    const int seg = std::stoi(argv[2]), ring = std::stoi(argv[3]);
    const bool uvs = argc > 5 && std::string(argv[4]) == "uvs";
    if (kind == "torus") furlab::test::write_bytes(out, furlab::test::torus_obj(seg, ring, uvs));
    else if (kind == "blob") furlab::test::write_bytes(out, furlab::test::blob_obj(seg, ring));
    else if (kind == "skinned" && argc == 6)
        furlab::test::write_bytes(out, furlab::test::bending_cylinder_gltf({}, seg, ring, std::stoi(argv[4])));
    else {
        std::fprintf(stderr, "furlab_make_mesh: unknown mesh '%s'\n", kind.c_str());
        return 2;
    }
    return 0;
}
