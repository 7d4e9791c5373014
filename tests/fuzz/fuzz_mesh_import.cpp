// fuzz_mesh_import.cpp: libFuzzer target for the mesh path as furlab takes it: the
// bytes (the first one picks the format's extension) written to a file and imported
// through the import worker (geometry/mesh_worker.hpp), the real furlab executable
// named by FURLAB_FUZZ_WORKER. Whatever the worker does with them (a mesh, an error,
// a crash, a memory bomb, a hang), this process must get a validated mesh or one line
// naming the file, and never crash itself. Built and run by scripts/fuzz-meshes,
// seeded with the files tests/fuzz/mesh_seeds.cpp writes.
#include "geometry/mesh_worker.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

const char* const kExtensions[] = {"obj", "gltf", "glb", "fbx", "ply", "stl", "dae"};
std::filesystem::path g_dir;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const char* worker = std::getenv("FURLAB_FUZZ_WORKER");
    if (!worker) {
        std::fprintf(stderr, "fuzz_mesh_import: set FURLAB_FUZZ_WORKER to the furlab executable\n");
        std::exit(2);
    }
    furlab::set_import_worker(worker);
    g_dir = std::filesystem::temp_directory_path() / ("furlab-fuzz-mesh-" + std::to_string(::getpid()));
    std::filesystem::create_directories(g_dir);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 1) return 0;
    const std::filesystem::path file = g_dir / (std::string("input.") + kExtensions[data[0] % 7]);
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
    furlab::ImportLimits limits;
    limits.max_memory = size_t{1} << 30;  // a fuzz run is many; each worker gets less
    limits.max_cpu_s = 5;
    limits.timeout_s = 8;
    std::string error;
    std::optional<furlab::Mesh> mesh = furlab::import_mesh(file, error, {}, nullptr, limits);
    if (mesh) {
        if (mesh->vertices.empty() || mesh->indices.empty() || mesh->indices.size() % 3) __builtin_trap();
    } else if (error.rfind(file.string() + ": ", 0) != 0 || error.find('\n') != std::string::npos) {
        __builtin_trap();
    }
    return 0;
}
