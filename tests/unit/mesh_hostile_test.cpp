// mesh_hostile_test.cpp: the red-team classes of issue #23, each with a file built here:
// crashes (lying Collada counts, 20,000-deep node chains), memory bombs (a PLY or glb
// declaring gigabytes, a glTF DAG, a 16384x16384 PNG header), hangs (a buffer that is
// a FIFO), reads outside the model's folder (absolute and ../ buffer URIs, mtllib,
// map_Kd, a symlink leading out), and formats the extension does not name. Each must
// give one line naming the file, from the import worker, with the test process alive;
// the files assimp was asked for are checked from the folder file system's log.
#include "assets/image_io.hpp"
#include "geometry/mesh_wire.hpp"
#include "geometry/mesh_worker.hpp"
#include "tests/cli_runner.hpp"
#include "tests/hostile_files.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cmath>
#include <sys/stat.h>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
    static const fs::path d = test::fresh_dir("hostile") / "model";
    fs::create_directories(d);
    return d;
}

// Imports `name` holding `bytes` through the worker: the error, which must name the
// file in one line. The time is printed (the issue asks for under 10 s; the bound
// here only catches a hang, since the machine's load varies).
std::string refused(const std::string& name, const std::string& bytes) {
    const fs::path f = dir() / name;
    test::write_bytes(f, bytes);
    std::string error;
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<Mesh> m = import_mesh(f, error);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%-24s %6.2f s  %s\n", name.c_str(), s, error.c_str());
    EXPECT_FALSE(m) << name;
    EXPECT_LT(s, 60.0) << name;
    EXPECT_EQ(error.rfind(f.string() + ": ", 0), 0u) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    return error;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Every file the import read lies in the model's folder; the names in `refused` were
// asked for and refused.
void expect_only_inside(const ImportReport& r, const std::vector<std::string>& refused_names) {
    for (const ModelFileAccess& a : r.files.accesses) {
        if (!a.allowed) continue;
        EXPECT_TRUE(lies_inside(a.file, dir())) << a.file;
    }
    for (const std::string& n : refused_names) {
        bool seen = false;
        for (const ModelFileAccess& a : r.files.accesses) seen |= has(a.asked, n) && !a.allowed;
        EXPECT_TRUE(seen) << n << " was not asked for and refused";
    }
}

}  // namespace

TEST(MeshHostile, CrashingFilesEndTheWorkerNotTheCaller) {
    // Each of these crashed furlab inside assimp (SIGSEGV); now the worker's end is a line.
    for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
             {"count-zero.dae", test::lying_collada("0", "1 1 1 -1 -1 1 -1 1 -1 1 -1 -1")},
             {"count-minus.dae", test::lying_collada("-1", "1 1 1 -1 -1 1 -1 1 -1 1 -1 -1")},
             {"chain.gltf", test::chained_gltf(20000)},
             {"nested.dae", test::nested_collada(20000)}}) {
        const std::string e = refused(name, bytes);
        EXPECT_FALSE(has(e, "cancelled")) << e;
    }
    // count="1" holding 9 values: assimp reads past its array's end, which may crash,
    // fail or, by chance of what lies there, give a mesh; whichever, it arrives here
    // validated (finite, unit, in range) or as one line, and this process goes on.
    const fs::path one = dir() / "count-one.dae";
    test::write_bytes(one, test::lying_collada("1", "1 1 1 -1 -1 1 -1 1 -1"));
    std::string error;
    if (!import_mesh(one, error)) {
        EXPECT_EQ(error.rfind(one.string() + ": ", 0), 0u) << error;
    }
    const std::string chain = refused("chain2.gltf", test::chained_gltf(20000));
    EXPECT_TRUE(has(chain, "crashed (SIGSEGV); the file is damaged or hostile") || has(chain, "stopped without"))
        << chain;
}

TEST(MeshHostile, DeclaredSizesAreCheckedBeforeAnythingIsAllocated) {
    const std::string ply = refused("bomb.ply", test::ply_declaring("100000000"));
    EXPECT_TRUE(has(ply, "declares 100000000 vertex elements")) << ply;
    const std::string glb = refused("bomb.glb", test::glb_with_json_length(0xFFFFFFF0u));
    EXPECT_TRUE(has(glb, "declares a JSON chunk of 4294967280 bytes")) << glb;
    const std::string stl = refused("short.stl", std::string(80, ' ') + std::string("\xff\xff\xff\x0f", 4));
    EXPECT_TRUE(has(stl, "binary STL declaring")) << stl;
}

TEST(MeshHostile, AGltfDagThatBlowsUpMeetsTheMemoryLimit) {
    // 2^40 instances of a triangle once expanded: the worker's 2 GiB ends it.
    const std::string e = refused("dag.gltf", test::dag_gltf(40));
    EXPECT_TRUE(has(e, "memory") || has(e, "crashed") || has(e, "stopped") || has(e, "CPU")) << e;
}

TEST(MeshHostile, ABufferThatIsAFifoIsRefusedWithoutWaiting) {
    const fs::path fifo = dir() / "pipe.bin";
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const std::string e = refused("fifo.gltf", test::triangle_gltf("pipe.bin"));
    EXPECT_TRUE(has(e, "pipe.bin") && has(e, "FIFO")) << e;
}

TEST(MeshHostile, BuffersOutsideTheModelsFolderAreNeverOpened) {
    test::write_bytes(dir().parent_path() / "outside.bin", std::string(44, '\0'));
    for (const std::string uri : {"/etc/passwd", "../../../../etc/shadow", "../outside.bin"}) {
        const fs::path f = dir() / "escape.gltf";
        test::write_bytes(f, test::triangle_gltf(uri));
        std::string error;
        ImportReport report;
        EXPECT_FALSE(import_mesh_here(f, error, {}, &report)) << uri;
        EXPECT_TRUE(has(error, "outside the model's folder")) << error;
        expect_only_inside(report, {fs::path(uri).filename().string()});
        EXPECT_TRUE(has(refused("escape-" + std::to_string(uri.size()) + ".gltf", test::triangle_gltf(uri)),
                        "outside the model's folder"));
    }
    // A symlink in the folder that leads out of it is judged by where it leads.
    fs::remove(dir() / "link.bin");
    fs::create_symlink(dir().parent_path() / "outside.bin", dir() / "link.bin");
    EXPECT_TRUE(has(refused("link.gltf", test::triangle_gltf("link.bin")), "outside the model's folder"));
}

TEST(MeshHostile, MtllibAndMapKdOutsideTheFolderAreWarningsAndNotRead) {
    test::write_bytes(dir().parent_path() / "stolen.mtl", "newmtl m\nKd 1 0 0\n");
    test::write_bytes(dir() / "own.mtl", "newmtl m\nKd 1 1 1\nmap_Kd ../secret.png\n");
    const std::string obj = test::cube_obj();
    for (const std::string& lib : std::vector<std::string>{"../stolen.mtl", (dir().parent_path() / "stolen.mtl").string()}) {
        const fs::path f = dir() / "stealing.obj";
        test::write_bytes(f, "mtllib " + lib + "\nusemtl m\n" + obj);
        std::string error;
        ImportReport report;
        ASSERT_TRUE(import_mesh_here(f, error, {}, &report)) << error;
        expect_only_inside(report, {"stolen.mtl"});
        ASSERT_FALSE(report.warnings.empty());
        EXPECT_TRUE(has(report.warnings.front(), "outside the model's folder")) << report.warnings.front();
    }
    const fs::path f = dir() / "texture.obj";
    test::write_bytes(f, "mtllib own.mtl\nusemtl m\n" + obj);
    std::string error;
    ImportDetails details;
    std::optional<Mesh> m = import_mesh(f, error, {}, &details);
    const std::vector<std::string>& warnings = details.warnings;
    ASSERT_TRUE(m) << error;
    EXPECT_EQ(m->color_texture, "");  // not read, not drawn
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_TRUE(has(warnings[0], "secret.png lies outside the model's folder")) << warnings[0];
}

TEST(MeshHostile, OnlyTheListedFormatsEachByItsOwnImporter) {
    const std::string off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n";
    EXPECT_TRUE(has(refused("model.txt", off), "not a mesh format furlab reads (it reads .obj, .gltf"));
    EXPECT_TRUE(has(refused("model.png", "xof 0303txt 0032\nMesh {}\n"), "not a mesh format"));
    EXPECT_TRUE(has(refused("obj.glb", test::cube_obj()), "not a binary glTF file"));
    EXPECT_TRUE(has(refused("obj.dae", test::cube_obj()), "not a Collada file"));
    EXPECT_TRUE(has(refused("stl.ply", test::tetra_stl()), "not a PLY file"));
    EXPECT_TRUE(has(refused("glb.gltf", test::triangle_glb()), "not a glTF file"));
    EXPECT_TRUE(has(refused("glb.obj", test::triangle_glb()), "not an OBJ file"));
}

TEST(MeshHostile, EachFileIsReadOnceTheModelIncluded) {
    // A buffer named by two buffers, and the model that assimp opens again by path.
    float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    uint16_t idx[4] = {0, 1, 2, 0};
    std::string bin(reinterpret_cast<const char*>(pos), sizeof pos);
    bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
    test::write_bytes(dir() / "tri.bin", bin);
    std::string gltf = test::triangle_gltf("tri.bin");
    const std::string one = R"("buffers":[{"byteLength":44,"uri":"tri.bin"}])";
    gltf.replace(gltf.find(one), one.size(),
                 R"("buffers":[{"byteLength":44,"uri":"tri.bin"},{"byteLength":44,"uri":"./tri.bin"}])");
    const fs::path f = dir() / "once.gltf";
    test::write_bytes(f, gltf);
    std::string error;
    ImportReport report;
    ASSERT_TRUE(import_mesh_here(f, error, {}, &report)) << error;
    int bin_reads = 0, model_reads = 0, model_asks = 0;
    for (const ModelFileAccess& a : report.files.accesses) {
        bin_reads += has(a.file, "tri.bin") && a.from_disk;
        model_asks += has(a.file, "once.gltf");
        model_reads += has(a.file, "once.gltf") && a.from_disk;
    }
    EXPECT_EQ(bin_reads, 1);
    EXPECT_GE(model_asks, 1);  // assimp does open it by path...
    EXPECT_EQ(model_reads, 0);  // ...and gets the bytes read before it started
}

TEST(MeshHostile, CancelKillsTheWorkerAtOnce) {
    const fs::path f = dir() / "big.obj";
    test::write_bytes(f, test::blob_obj(400, 200));
    std::string error;
    int calls = 0;
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_FALSE(import_mesh(f, error, [&](float) { return ++calls < 3; }));
    EXPECT_EQ(error, f.string() + ": cancelled");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(MeshHostile, AProgramThatIsNoWorkerIsSaidSo) {
    const std::string kept = import_worker();
    set_import_worker("/bin/true");
    const std::string e = refused("cube.obj", test::cube_obj());
    set_import_worker(kept);
    EXPECT_TRUE(has(e, "did not start as one")) << e;
}

// Feeds a whole mesh record to a Reader in reads of `step` bytes, as the pipe would.
std::optional<Mesh> received(const Mesh& m, size_t step, std::string& error, size_t cut = 0) {
    const wire::MeshParts parts = wire::mesh_record(m);
    std::string bytes = wire::hello_record() + wire::progress_record(0.5f) + parts.head + std::string(parts.vertices) +
                        std::string(parts.indices) + parts.tail;
    bytes.resize(bytes.size() - cut);
    wire::Reader reader(size_t{1} << 30);
    for (size_t at = 0; at < bytes.size();) {
        const wire::Reader::Space s = reader.space();
        const size_t n = std::min({step, s.size, bytes.size() - at});
        std::memcpy(s.at, bytes.data() + at, n);
        at += n;
        if (!reader.advance(n)) {
            error = reader.error();
            return std::nullopt;
        }
    }
    EXPECT_EQ(reader.messages.size(), 2u);
    if (!reader.mesh) error = reader.mid_record() ? "cut short" : "no mesh";
    return std::move(reader.mesh);
}

TEST(MeshWire, TheParentAcceptsOnlyAWellFormedMesh) {
    Mesh good = make_sphere(8, 4);
    good.name = "ball.obj";
    good.up_axis = "z";
    std::string error;
    for (size_t step : {size_t{1}, size_t{7}, size_t{1} << 20}) {
        std::optional<Mesh> back = received(good, step, error);
        ASSERT_TRUE(back) << error;
        EXPECT_EQ(back->name, "ball.obj");
        EXPECT_EQ(back->up_axis, "z");
        EXPECT_EQ(back->indices, good.indices);
        EXPECT_EQ(std::memcmp(back->vertices.data(), good.vertices.data(), good.vertices.size() * sizeof(Vertex)), 0);
    }
    Mesh bad = good;
    bad.indices[7] = static_cast<uint32_t>(bad.vertices.size());
    EXPECT_FALSE(received(bad, 64, error));
    EXPECT_TRUE(has(error, "index 7")) << error;
    bad = good;
    bad.vertices[3].position.y = std::nanf("");
    EXPECT_FALSE(received(bad, 64, error));
    EXPECT_TRUE(has(error, "vertex 3")) << error;
    bad = good;
    bad.up_axis = "x";
    EXPECT_FALSE(received(bad, 64, error));
    EXPECT_TRUE(has(error, "up axis")) << error;
    EXPECT_FALSE(received(good, 64, error, 4));
    EXPECT_EQ(error, "cut short");
    // A length over the cap is refused from the framing, before anything is allocated.
    wire::Reader reader(1024);
    std::string head = wire::mesh_record(good).head;
    std::memcpy(reader.space().at, head.data(), 9);
    EXPECT_FALSE(reader.advance(9));
    EXPECT_TRUE(has(reader.error(), "at most 1024")) << reader.error();
    wire::Reader unknown(1024);
    std::string z = wire::record(static_cast<wire::Record>('Z'), "x");
    std::memcpy(unknown.space().at, z.data(), 9);
    EXPECT_FALSE(unknown.advance(9));
}

TEST(ImageHeader, ASmallFileDeclaringAHugeImageIsRefusedBeforeDecoding) {
    std::string error;
    EXPECT_FALSE(decode_image(test::png_header(16384, 16384), "huge.png", error));
    EXPECT_EQ(error, "huge.png: is 16384x16384 pixels; furlab reads images of at most 8192x8192 and 64 Mpixels");
    EXPECT_FALSE(decode_image(test::png_header(8192, 8193), "tall.png", error));
    EXPECT_TRUE(has(error, "8192x8193")) << error;
    EXPECT_FALSE(decode_image(std::string("\x89PNG\r\n\x1a\n", 8), "stub.png", error));
    EXPECT_TRUE(has(error, "stub.png: not a PNG or JPEG")) << error;
}

// `preset check` used to call a preset naming a file that crashes assimp "ok": it now
// imports the model, in the worker, and reads the maps, header first.
TEST(MeshHostile, PresetCheckImportsTheModelAndReadsTheMaps) {
    const fs::path crash = dir() / "check-crash.gltf";
    test::write_bytes(crash, test::chained_gltf(20000));
    test::write_bytes(dir() / "huge.png", test::png_header(16384, 16384));
    test::write_bytes(dir() / "crash.json", R"({"format": "furlab-preset", "version": 1, "name": "c",
"params": {"model": "check-crash.gltf"}})");
    test::write_bytes(dir() / "map.json", R"({"format": "furlab-preset", "version": 1, "name": "m",
"params": {"color_map": "huge.png"}})");
    test::CliRun r = test::run_cli({"preset", "check", (dir() / "crash.json").string()});
    EXPECT_EQ(r.rc, 1);
    // "crashed (SIGSEGV)"; under AddressSanitizer, which reports the overflow and exits,
    // "stopped without an answer".
    EXPECT_TRUE(has(r.out, "crash.json: /params/model: " + crash.string() + ": the importer ")) << r.out;
    r = test::run_cli({"preset", "check", (dir() / "map.json").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(has(r.out, "/params/color_map: " + (dir() / "huge.png").string() + ": is 16384x16384 pixels")) << r.out;
}
