// mesh_seeds.cpp: writes the mesh fuzzer's seeds into the folder named on the command
// line: one generated file of each format the importer reads (tests/mesh_files.hpp),
// each prefixed with the byte fuzz_mesh_import.cpp reads as its extension, and a small
// skinned, animated glTF (tests/skinned_gltf.hpp) for the skeleton's path. Not a test.
#include "tests/mesh_files.hpp"
#include "tests/skinned_gltf.hpp"

#include <fstream>

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    using namespace furlab::test;
    const std::pair<int, std::string> seeds[] = {
        {0, torus_obj(8, 6, true)}, {0, cube_obj()},  {1, triangle_gltf()}, {2, triangle_glb()},
        {4, tetra_ply()},           {5, tetra_stl()}, {6, tetra_dae()}, {1, bending_cylinder_gltf({}, 4, 2)}};
    int n = 0;
    for (const auto& [ext, bytes] : seeds)
        std::ofstream(std::string(argv[1]) + "/seed-" + std::to_string(n++), std::ios::binary)
            << static_cast<char>(ext) << bytes;
    return 0;
}
