// cpu_bench.cpp: Google Benchmark for furlab's CPU work: building the meshes (done
// when the model changes) and choosing the shells' front-facing triangles (done every
// frame) and the noise texture (done when frequency or size change).
// Run: build/tests/furlab_cpu_bench. Speed is measured here, never asserted.
#include "renderer/front_faces.hpp"
#include "renderer/mesh.hpp"
#include "renderer/noise.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace furlab;

static void BM_MakeSphere(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(make_sphere());
}
BENCHMARK(BM_MakeSphere)->Unit(benchmark::kMicrosecond);

static void BM_MakeTeapot(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(make_teapot());
}
BENCHMARK(BM_MakeTeapot)->Unit(benchmark::kMillisecond);

static void BM_SelectFrontFaces(benchmark::State& state) {
    Mesh m = state.range(0) == 0 ? make_sphere() : make_teapot();
    FrontFaces ff(m);
    std::vector<uint32_t> out;
    float angle = 0;
    for (auto _ : state) {
        angle += 0.01f;
        ff.select(glm::vec3(3 * std::sin(angle), 1.0f, 3 * std::cos(angle)), 0.3f, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetLabel(m.name);
}
BENCHMARK(BM_SelectFrontFaces)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Regenerated whenever the artist changes the frequency: the budget is 5 ms
// for 512x512, so a drag never stalls the editor.
static void BM_MakeNoise(benchmark::State& state) {
    const int size = static_cast<int>(state.range(0));
    uint32_t seed = 1;
    for (auto _ : state) benchmark::DoNotOptimize(make_noise(size, seed++));
}
BENCHMARK(BM_MakeNoise)->Arg(256)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
