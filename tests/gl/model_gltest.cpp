// model_gltest.cpp: an artist's own mesh file as the model, end to end: `render
// --model FILE` grows strands on a UV-less mesh (automatic UVs carry the fur
// pattern as well as the file's own UVs do), a bad file is exit 1 with one line, a
// preset finds its model beside it and names both when the model is gone, and
// `bench --model FILE` runs.
#include "assets/image_io.hpp"
#include "tests/cli_runner.hpp"
#include "tests/gl/gl_test_files.hpp"
#include "tests/mesh_files.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

fs::path dir() { return test::once_dir("model-gl"); }

Image render_file(const std::vector<std::string>& extra) {
    return test::render_png(dir() / "out.png", "200x150", extra);
}

// Strand detail: mean absolute luminance step between horizontal neighbours, over
// the pixels that are not background. A surface with no fur pattern (constant UVs)
// is smooth shading, with steps near zero.
double strand_contrast(const Image& img) {
    double sum = 0;
    size_t n = 0;
    const auto* bg = img.at(0, 0);
    for (int y = 0; y < img.height; ++y)
        for (int x = 1; x < img.width; ++x) {
            const auto *a = img.at(x - 1, y), *b = img.at(x, y);
            if (std::abs(a[0] - bg[0]) + std::abs(a[1] - bg[1]) + std::abs(a[2] - bg[2]) < 12) continue;
            if (std::abs(b[0] - bg[0]) + std::abs(b[1] - bg[1]) + std::abs(b[2] - bg[2]) < 12) continue;
            sum += std::abs((a[0] + a[1] + a[2]) - (b[0] + b[1] + b[2])) / 3.0;
            ++n;
        }
    return n > 500 ? sum / n : 0.0;
}

}  // namespace

TEST(Model, StrandsGrowOnAUvLessMesh) {
    const fs::path with_uvs = dir() / "torus.obj", bare = dir() / "bare.obj", flat_uvs = dir() / "flat.obj";
    test::write_bytes(with_uvs, test::torus_obj(96, 48, true));
    test::write_bytes(bare, test::torus_obj(96, 48, false));
    // Every UV the same point (zero-area UVs, as scans and CAD exports have): not
    // usable, so it gets the automatic UVs too.
    std::istringstream in(test::torus_obj(96, 48, true));
    std::string flat, line;
    while (std::getline(in, line)) flat += (line.rfind("vt ", 0) == 0 ? std::string("vt 0.5 0.5") : line) + "\n";
    test::write_bytes(flat_uvs, flat);
    const std::vector<std::string> view = {"--view", "20,35", "--set", "antialias=false", "--set", "blur=none"};
    auto with = [&](const fs::path& f) {
        std::vector<std::string> a = {"--model", f.string()};
        a.insert(a.end(), view.begin(), view.end());
        return a;
    };
    const double c_uvs = strand_contrast(render_file(with(with_uvs)));
    const double c_bare = strand_contrast(render_file(with(bare)));
    const double c_flat = strand_contrast(render_file(with(flat_uvs)));
    EXPECT_GT(c_uvs, 4.0);
    EXPECT_GT(c_bare, 0.6 * c_uvs) << "automatic UVs carry the pattern: " << c_bare << " vs " << c_uvs;
    EXPECT_GT(c_flat, 0.6 * c_uvs) << "zero-area UVs are replaced: " << c_flat << " vs " << c_uvs;
}

TEST(Model, BadFileIsExitOneWithOneLine) {
    const fs::path bad = dir() / "flat.obj";
    test::write_bytes(bad, "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
    const fs::path out = dir() / "bad.png";
    test::CliRun r = test::run_cli({"render", "--model", bad.string(), "--out", out.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_EQ(r.err, "furlab render: " + bad.string() + ": no surface to grow fur on (every triangle has zero area)\n");
    EXPECT_FALSE(fs::exists(out));
    r = test::run_cli({"render", "--set", "model=" + (dir() / "none.obj").string(), "--out", out.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find((dir() / "none.obj").string() + ": cannot open"), std::string::npos) << r.err;
}

TEST(Model, PresetFindsItsModelBesideItAndNamesBothWhenItIsGone) {
    const fs::path folder = dir() / "look", away = dir() / "away";
    fs::create_directories(folder);
    fs::create_directories(away);
    test::write_bytes(folder / "torus.obj", test::torus_obj(48, 24, true));
    const std::string preset = R"({"format": "furlab-preset", "version": 1, "params": {"model": "torus.obj", "shells": 8}})";
    test::write_bytes(folder / "look.json", preset);
    test::write_bytes(away / "look.json", preset);
    const fs::path out = dir() / "preset.png";
    // The working directory is not the preset's folder: the path is the preset's.
    test::CliRun r = test::run_cli({"render", "--size", "64x48", "--preset", (folder / "look.json").string(), "--out", out.string()});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("torus.obj"), std::string::npos) << r.out;
    r = test::run_cli({"render", "--size", "64x48", "--preset", (away / "look.json").string(), "--out", out.string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find((away / "torus.obj").string() + ": cannot open"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(the model of preset " + (away / "look.json").string() + ")"), std::string::npos) << r.err;
    // preset check learns the key: the model beside it is fine, a missing one is not.
    EXPECT_EQ(test::run_cli({"preset", "check", (folder / "look.json").string()}).rc, 0);
    r = test::run_cli({"preset", "check", (away / "look.json").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.out.find("/params/model: " + (away / "torus.obj").string() + ": no such file"), std::string::npos) << r.out;
    // --model on top of the preset replaces its model.
    r = test::run_cli({"render", "--size", "64x48", "--preset", (away / "look.json").string(), "--model", "teapot", "--out", out.string()});
    EXPECT_EQ(r.rc, 0) << r.err;
}

TEST(Model, BenchTakesAModelFile) {
    const fs::path f = dir() / "bench.obj";
    test::write_bytes(f, test::torus_obj(48, 24, false));
    test::CliRun r = test::run_cli({"bench", "--size", "64x48", "--frames", "2", "--model", f.string()});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("bench.obj"), std::string::npos) << r.out;
}
