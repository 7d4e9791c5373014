// mesh_worker_main.cpp: the import worker's own side, the hidden `__import-mesh`
// command (see mesh_worker.hpp): it limits itself (address space, CPU, no core),
// greets, imports through import_mesh_here with progress records, and writes the
// warnings and the mesh, or the error, to its standard output. It ends with _Exit:
// nothing of the importer's is worth tearing down, and the parent waits for EOF.
#include "geometry/mesh_wire.hpp"
#include "geometry/mesh_worker.hpp"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <string_view>
#include <sys/resource.h>
#include <unistd.h>

namespace furlab {
namespace {

void write_all(int fd, std::string_view bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) std::_Exit(4);  // the parent is gone: nobody to tell
        done += static_cast<size_t>(n);
    }
}

}  // namespace

int run_import_worker(const std::vector<std::string>& args) {
    // The worker's own import is timed from here: what comes before (the spawn, the
    // dynamic loader) and after (the pipe) is the worker's cost, reported apart.
    const auto started = std::chrono::steady_clock::now();
    auto seconds_since_start = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    };
    std::string file;
    size_t max_memory = ImportLimits{}.max_memory;
    long max_cpu = ImportLimits{}.max_cpu_s;
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--max-memory" && i + 1 < args.size()) max_memory = std::stoull(args[++i]);
        else if (args[i] == "--max-cpu" && i + 1 < args.size()) max_cpu = std::stol(args[++i]);
        else file = args[i];
    }
    rlimit core{0, 0};
    setrlimit(RLIMIT_CORE, &core);
    // SIGXCPU at the soft limit, SIGKILL a little later should it be caught.
    rlimit cpu{static_cast<rlim_t>(max_cpu), static_cast<rlim_t>(max_cpu + 5)};
    setrlimit(RLIMIT_CPU, &cpu);
#if !defined(__SANITIZE_ADDRESS__)
    rlimit as{max_memory, max_memory};
    setrlimit(RLIMIT_AS, &as);
#endif
    write_all(STDOUT_FILENO, wire::hello_record());
    float sent = 0.0f;
    auto progress = [&](float f) {
        if (f >= sent + 0.01f || f >= 1.0f) {
            write_all(STDOUT_FILENO, wire::progress_record(f));
            sent = f;
        }
        return true;
    };
    std::string error;
    ImportReport report;
    std::optional<Mesh> mesh;
    try {
        mesh = import_mesh_here(file, error, progress, &report);
        for (const std::string& w : report.warnings)
            write_all(STDOUT_FILENO, wire::record(wire::Record::warning, w.substr(0, wire::kMaxMessageBytes)));
        if (mesh) {
            // Straight from the mesh's vectors: no copy of a 100 MB mesh.
            const wire::MeshParts parts = wire::mesh_record(*mesh);
            write_all(STDOUT_FILENO, wire::timing_record(seconds_since_start()));
            write_all(STDOUT_FILENO, parts.head);
            write_all(STDOUT_FILENO, parts.vertices);
            write_all(STDOUT_FILENO, parts.indices);
            write_all(STDOUT_FILENO, parts.tail);
        }
    } catch (const std::bad_alloc&) {
        write_all(STDOUT_FILENO, wire::record(wire::Record::error, import_out_of_memory(file, max_memory)));
        std::_Exit(3);
    } catch (const std::exception& e) {
        error = file + ": cannot be read as a mesh: " + e.what();
        mesh.reset();
    }
    if (mesh) std::_Exit(0);
    // assimp catches std::bad_alloc itself and reports it as its error text.
    const bool oom = error.find("bad_alloc") != std::string::npos;
    if (oom) error = import_out_of_memory(file, max_memory);
    write_all(STDOUT_FILENO, wire::record(wire::Record::error, error.substr(0, wire::kMaxMessageBytes)));
    std::_Exit(oom ? 3 : 1);
}

}  // namespace furlab
