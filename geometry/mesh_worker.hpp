// mesh_worker.hpp: every mesh import runs in a child process, the import worker: the
// same executable started (posix_spawn) with the hidden command `__import-mesh`,
// under resource limits (address space, CPU time, no core dump). assimp has crashed
// on files of a few kilobytes and grown past 4 GB on files of a few hundred bytes;
// in the worker a crash, a memory bomb or a runaway parse ends that process only, and
// the caller gets one line ("cat.glb: the importer crashed (SIGSEGV); the file is
// damaged or hostile") while its old model keeps drawing. The mesh comes back over a
// pipe (mesh_wire), validated before it is used. Cancelling kills the worker at once.
// Not here: the importer itself (mesh_import, which the worker runs).
#pragma once

#include "geometry/mesh_import.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace furlab {

struct ImportLimits {
    size_t max_memory = size_t{2} << 30;  // address space of the worker (RLIMIT_AS)
    int max_cpu_s = 300;                  // CPU seconds (RLIMIT_CPU): a 1M-triangle mesh takes ~8
    double timeout_s = 900;               // wall clock, for a worker that sleeps or waits
};

// The limits import_mesh uses: ImportLimits{}, with FURLAB_IMPORT_MEMORY_MB (the
// option to raise the memory limit for a truly huge model) read from the environment.
ImportLimits default_import_limits();

// The executable started as the worker. furlab's main sets /proc/self/exe; a test
// program sets the furlab it was built with. Until one is set, imports fail.
void set_import_worker(const std::string& executable);
const std::string& import_worker();

// What an import said besides its mesh, and what the worker cost.
struct ImportDetails {
    std::vector<std::string> warnings;  // a texture outside the folder, a missing .mtl, ...
    double total_s = 0;                 // from the spawn to the worker's end, as the caller waited
    double worker_s = 0;                // of which the worker's own import (its start to the mesh ready)
    size_t received_bytes = 0;          // what came over the pipe
};

// The mesh in `path`, imported by a worker under `limits`: what import_mesh_here
// gives, with a crash, a limit or a timeout as "FILE: what happened". `details`
// (may be null) gets the warnings and the timings.
std::optional<Mesh> import_mesh(const std::filesystem::path& path, std::string& error,
                                const ImportProgress& progress = {}, ImportDetails* details = nullptr,
                                const ImportLimits& limits = default_import_limits());

// The worker's side: `args` after `__import-mesh` (FILE --max-memory N --max-cpu S);
// sets its limits, imports FILE and writes the records to standard output. The exit
// status says how it ended (0 a mesh, 1 an error record, 3 out of memory).
int run_import_worker(const std::vector<std::string>& args);

// "FILE: importing it needs more than 2 GiB of memory, the importer's limit (...)".
std::string import_out_of_memory(const std::string& name, size_t limit);

}  // namespace furlab
