// export_gltest.cpp: `furlab render --frames` end to end, in-process: a PNG sequence
// has its N frames; a 360-degree turntable of N frames loops (its frame k equals
// frame 2k of a 2N-frame one, and frame 0 is the still render); the animated WebP,
// decoded with libwebp's demux API, has the frame count, size and endless loop asked
// for, with no temporary left; a bad pattern fails before any rendering.
#include "assets/image_io.hpp"
#include "renderer/webp_animation.hpp"
#include "tests/cli_runner.hpp"
#include "tests/gl/gl_test_files.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

using namespace furlab;
using test::png;
namespace fs = std::filesystem;

TEST(Export, TurntableFramesLoopAndMatchTheStillRender) {
    const fs::path dir = test::fresh_dir("export-turn");
    const std::vector<std::string> look = {"--size", "96x72", "--model", "teapot", "--set", "wind_strength=0"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = {"render"};
        a.insert(a.end(), look.begin(), look.end());
        a.insert(a.end(), extra.begin(), extra.end());
        return test::run_cli(a);
    };
    test::CliRun r = with({"--frames", "4", "--turntable", "360", "--out", (dir / "a-%02d.png").string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.err.find("frame 4/4"), std::string::npos) << r.err;
    r = with({"--frames", "8", "--turntable", "360", "--out", (dir / "b-%02d.png").string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    r = with({"--out", (dir / "still.png").string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.path().filename().string().rfind("a-", 0) == 0;
    EXPECT_EQ(files, 4);
    EXPECT_EQ(png(dir / "a-00.png").rgba, png(dir / "still.png").rgba) << "frame 0 is the model unturned";
    EXPECT_EQ(png(dir / "a-01.png").rgba, png(dir / "b-02.png").rgba) << "a quarter turn either way";
    EXPECT_EQ(png(dir / "a-03.png").rgba, png(dir / "b-06.png").rgba);
    EXPECT_NE(png(dir / "a-00.png").rgba, png(dir / "a-01.png").rgba) << "the teapot did turn";
}

TEST(Export, AnimatedWebPHasItsFramesSizeAndLoop) {
    const fs::path dir = test::fresh_dir("export-webp");
    const fs::path out = dir / "turn.webp";
    test::CliRun r = test::run_cli({"render", "--size", "80x60", "--frames", "6", "--fps", "12", "--turntable",
                                    "360", "--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("6 frames, 80x60, turning 360 degrees"), std::string::npos) << r.out;
    int frames = 0, w = 0, h = 0, loops = -1;
    std::string err;
    ASSERT_TRUE(webp_animation_info(out.string(), frames, w, h, loops, err)) << err;
    EXPECT_EQ(frames, 6);
    EXPECT_EQ(w, 80);
    EXPECT_EQ(h, 60);
    EXPECT_EQ(loops, 0) << "0: loops forever";
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "left " << e.path();
}

TEST(Export, BadPatternsFailBeforeRendering) {
    const fs::path dir = test::fresh_dir("export-bad");
    test::CliRun r = test::run_cli({"render", "--frames", "3", "--out", (dir / "frame.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("needs a %d for the frame number"), std::string::npos) << r.err;
    r = test::run_cli({"render", "--frames", "3", "--out", (dir / "nope" / "f-%d.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
    r = test::run_cli({"render", "--turntable", "360", "--out", (dir / "x.png").string()});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("need --frames N"), std::string::npos) << r.err;
    r = test::run_cli({"render", "--frames=0", "--out", (dir / "f-%d.png").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(fs::is_empty(dir));
}
