// import_bench.cpp: Google Benchmark for the import worker's cost: each iteration
// imports the same mesh in this process (import_mesh_here) and through the worker
// (import_mesh: spawn, limits, the pipe, validation), alternating the two so the
// machine's noise falls on both, and reports both times and the overhead as counters.
// The mesh is FURLAB_BENCH_MESH when set (a 1M-triangle file by hand:
// `build/tests/furlab_make_mesh blob 1000 501 > /tmp/blob.obj`), else a generated
// 20,000-triangle blob (what ctest runs, briefly). Speed is measured here, never asserted.
#include "geometry/mesh_worker.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>

using namespace furlab;

static void BM_ImportInProcessAndThroughTheWorker(benchmark::State& state) {
    std::filesystem::path file;
    if (const char* given = std::getenv("FURLAB_BENCH_MESH")) file = given;
    else {
        file = test::fresh_dir("import-bench") / "blob.obj";
        test::write_bytes(file, test::blob_obj(100, 101));
    }
    double here_s = 0, worker_s = 0, own_s = 0, mb = 0;
    size_t triangles = 0;
    auto seconds = [](auto t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    for (auto _ : state) {
        std::string error;
        auto t0 = std::chrono::steady_clock::now();
        std::optional<Mesh> a = import_mesh_here(file, error);
        here_s += seconds(t0);
        t0 = std::chrono::steady_clock::now();
        ImportDetails d;
        std::optional<Mesh> b = import_mesh(file, error, {}, &d);
        worker_s += seconds(t0);
        own_s += d.worker_s;
        mb = static_cast<double>(d.received_bytes) / 1e6;
        if (!a || !b) {
            state.SkipWithError(error.c_str());
            return;
        }
        triangles = b->triangle_count();
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["in_process_s"] = here_s / n;
    state.counters["worker_s"] = worker_s / n;
    // The worker's own cost: the spawn, its loader, the pipe and the validation, i.e.
    // all but its import; against the import it carries.
    state.counters["worker_import_s"] = own_s / n;
    state.counters["spawn_transfer_pct"] = 100.0 * (worker_s - own_s) / own_s;
    state.counters["vs_in_process_pct"] = 100.0 * (worker_s - here_s) / here_s;
    state.counters["MB"] = mb;
}
BENCHMARK(BM_ImportInProcessAndThroughTheWorker)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
