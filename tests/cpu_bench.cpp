// cpu_bench.cpp: Google Benchmark for furlab's CPU work: building the meshes (done
// when the model changes) and choosing the shells' front-facing triangles (done every
// frame) and the noise texture (done when frequency or size change).
// At 1,000,000 triangles (a fine sphere standing in for an imported mesh) the two
// per-frame costs that grow with the mesh are measured too: front-face selection and
// the silhouette edges' fins (and their adjacency, built once per model); and
// preparing an imported mesh of that size. And the fur's inertia
// simulation, once per frame at 60 and 24 fps (4 and 10 fixed steps).
// Run: build/tests/furlab_cpu_bench. Speed is measured here, never asserted.
#include "geometry/front_faces.hpp"
#include "geometry/fur_dynamics.hpp"
#include "geometry/mesh.hpp"
#include "geometry/mesh_pick.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/silhouette_edges.hpp"
#include "geometry/noise.hpp"
#include "groom/brush.hpp"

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

// 1000 x 501 quads less the pole rows: 1,000,000 triangles.
static const Mesh& million() {
    static const Mesh m = make_sphere(1000, 501);
    return m;
}

static void BM_SelectFrontFaces1M(benchmark::State& state) {
    FrontFaces ff(million());
    std::vector<uint32_t> out;
    float angle = 0;
    for (auto _ : state) {
        angle += 0.01f;
        ff.select(glm::vec3(3 * std::sin(angle), 1.0f, 3 * std::cos(angle)), 0.3f, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetLabel(std::to_string(million().triangle_count()) + " triangles");
}
BENCHMARK(BM_SelectFrontFaces1M)->Unit(benchmark::kMillisecond);

static void BM_SilhouetteFins1M(benchmark::State& state) {
    SilhouetteEdges edges(million());
    std::vector<FinVertex> fins;
    float angle = 0;
    for (auto _ : state) {
        angle += 0.01f;
        benchmark::DoNotOptimize(edges.build_fins(glm::vec3(3 * std::sin(angle), 1.0f, 3 * std::cos(angle)), fins));
    }
    state.SetLabel(std::to_string(million().triangle_count()) + " triangles");
}
BENCHMARK(BM_SilhouetteFins1M)->Unit(benchmark::kMillisecond);

// The silhouette edges' adjacency (weld, edge map, face frames): paid once per model,
// on a worker thread for a big one, but it is what a 1M-triangle load waits for.
static void BM_SilhouetteAdjacency1M(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(SilhouetteEdges::adjacency(million()).edges.size());
    state.SetLabel(std::to_string(million().triangle_count()) + " triangles");
}
BENCHMARK(BM_SilhouetteAdjacency1M)->Unit(benchmark::kMillisecond);

// What an imported 1M-triangle mesh without normals or UVs costs to prepare.
static void BM_PrepareMesh1M(benchmark::State& state) {
    RawMesh raw;
    for (const Vertex& v : million().vertices) raw.positions.push_back(v.position);
    raw.indices = million().indices;
    std::string error;
    for (auto _ : state) benchmark::DoNotOptimize(prepare_mesh(raw, error));
}
BENCHMARK(BM_PrepareMesh1M)->Unit(benchmark::kMillisecond)->Iterations(1);

// Regenerated whenever the artist changes the frequency: the budget is 5 ms
// for 512x512, so a drag never stalls the editor.
static void BM_MakeNoise(benchmark::State& state) {
    const int size = static_cast<int>(state.range(0));
    uint32_t seed = 1;
    for (auto _ : state) benchmark::DoNotOptimize(make_noise(size, seed++));
}
BENCHMARK(BM_MakeNoise)->Arg(256)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);

// One frame of a turning model: the pose's rotation vector and the fixed steps.
static void BM_FurDynamicsFrame(benchmark::State& state) {
    const double fps = static_cast<double>(state.range(0));
    FurDynamics d;
    d.reset(glm::mat4(1.0f));
    double angle = 0.0;
    for (auto _ : state) {
        angle += 1.5 / fps;
        const float a = static_cast<float>(angle);
        glm::mat4 model(1.0f);
        model[0][0] = std::cos(a), model[0][2] = -std::sin(a), model[2][0] = std::sin(a), model[2][2] = std::cos(a);
        d.advance(model, 1.0 / fps, 120.0f, 6.0f);
        benchmark::DoNotOptimize(d.lag());
    }
}
BENCHMARK(BM_FurDynamicsFrame)->Arg(60)->Arg(24)->Unit(benchmark::kNanosecond);

BENCHMARK_MAIN();

// One grooming dab on 1024x1024 maps (groom/brush.hpp; the bound: 2 ms), the
// brush of a usual radius on the sphere; and building the texels' surface points once.
static void BM_GroomDab1024(benchmark::State& state) {
    const furlab::Mesh sphere = furlab::make_sphere();
    const furlab::TexelSurface surface(sphere, 1024);
    furlab::GroomMaps maps;
    maps.size = 1024;
    furlab::Dab dab;
    dab.brush = state.range(0) == 0 ? furlab::Brush::comb : furlab::Brush::length;
    dab.radius = 0.15f;
    dab.direction = glm::vec3(1.0f, 0.0f, 0.0f);
    float angle = 0.0f;
    for (auto _ : state) {
        angle += 0.05f;  // a stroke moving over the surface
        dab.center = glm::vec3(std::sin(angle), 0.3f, std::cos(angle)) / std::sqrt(1.09f);
        benchmark::DoNotOptimize(furlab::apply_dab(maps, surface, dab));
    }
}
BENCHMARK(BM_GroomDab1024)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

static void BM_TexelSurface1024(benchmark::State& state) {
    const furlab::Mesh sphere = furlab::make_sphere();
    for (auto _ : state) benchmark::DoNotOptimize(furlab::TexelSurface(sphere, 1024).covered_count());
}
BENCHMARK(BM_TexelSurface1024)->Unit(benchmark::kMillisecond);

// The Groom mode's picking (geometry/mesh_pick.hpp): one ray against every triangle
// of a million, once a frame while the brush is over the model.
static void BM_PickMesh1M(benchmark::State& state) {
    float angle = 0.0f;
    for (auto _ : state) {
        angle += 0.01f;
        const glm::vec3 from(3.0f * std::sin(angle), 0.5f, 3.0f * std::cos(angle));
        benchmark::DoNotOptimize(furlab::pick_mesh(million(), from, glm::normalize(-from)));
    }
    state.SetLabel(std::to_string(million().triangle_count()) + " triangles");
}
BENCHMARK(BM_PickMesh1M)->Unit(benchmark::kMillisecond);
