// export_share_gltest.cpp: the editor's export and `furlab render --frames` run one
// frame loop (cli::FrameExporter). Driven by hand, a frame at a time into a target of
// the test's own, as the editor drives it between UI frames, it writes the same PNGs
// pixel for pixel as the command does for the same look and camera (a teapot with
// inertia, so that the fur's lag and its pre-rolled loop are in it too, and wind, so
// that the clip's time is), and its WebP has the frames asked for.
#include "app/cli/frame_export.hpp"
#include "assets/image_io.hpp"
#include "renderer/webp_animation.hpp"
#include "tests/cli_runner.hpp"
#include "tests/gl/gl_environment.hpp"
#include "tests/gl/gl_test_files.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

using namespace furlab;
using namespace furlab::cli;
using test::png;
namespace fs = std::filesystem;

TEST(ExportShare, FramesDrivenOneByOneEqualTheCommandsFrames) {
    const fs::path dir = test::fresh_dir("export-share");
    constexpr int kFrames = 5, kW = 96, kH = 72;
    test::CliRun r = test::run_cli({"render", "--size", "96x72", "--model", "teapot", "--set", "inertia=1",
                                    "--frames", "5", "--fps", "12", "--turntable", "360", "--out",
                                    (dir / "cli-%02d.png").string()});
    ASSERT_EQ(r.rc, 0) << r.err;

    Look p;
    p.scene.model = Model::teapot;
    p.motion.inertia = 1.0f;
    const ExportSettings s{kFrames, 12.0, true, 360.0, (dir / "own-%02d.png").string()};
    std::string error;
    const auto kind = check_export(s, error);
    ASSERT_TRUE(kind) << error;
    ASSERT_EQ(*kind, ExportKind::png_sequence);
    Renderer& renderer = test::renderer();
    RenderTarget target;
    ASSERT_TRUE(target.create(kW, kH, error)) << error;
    FrameExporter job(s, *kind, p, 0.0, kW, kH);
    const Camera camera = renderer.default_camera(p, static_cast<float>(kW) / kH);
    while (!job.all_drawn()) ASSERT_TRUE(job.step(renderer, camera, target, error)) << error;
    EXPECT_EQ(job.done(), kFrames);
    std::string written;
    ASSERT_TRUE(job.finish(written, error)) << error;
    EXPECT_EQ(written, frame_file(s.out, 0) + " .. " + frame_file(s.out, kFrames - 1));
    for (int i = 0; i < kFrames; ++i) {
        const Image a = png(frame_file((dir / "cli-%02d.png").string(), i)), b = png(frame_file(s.out, i));
        EXPECT_EQ(a.width, kW);
        EXPECT_TRUE(a.rgba == b.rgba) << "frame " << i << " differs from the command's";
    }
    EXPECT_NE(png(frame_file(s.out, 0)).rgba, png(frame_file(s.out, 1)).rgba) << "the teapot did turn";
    fs::remove_all(dir);
}

TEST(ExportShare, AWebPJobWritesNothingUntilFinished) {
    const fs::path dir = test::fresh_dir("export-share-webp");
    const ExportSettings s{3, 24.0, true, 90.0, (dir / "turn.webp").string()};
    std::string error;
    Renderer& renderer = test::renderer();
    RenderTarget target;
    ASSERT_TRUE(target.create(64, 48, error)) << error;
    Look p;
    FrameExporter job(s, ExportKind::webp, p, 0.0, 64, 48);
    const Camera camera = renderer.default_camera(p, 64.0f / 48.0f);
    while (!job.all_drawn()) {
        ASSERT_TRUE(job.step(renderer, camera, target, error)) << error;
        EXPECT_TRUE(fs::is_empty(dir)) << "a frame of a WebP is not a file of its own";
    }
    std::string written;
    ASSERT_TRUE(job.finish(written, error)) << error;
    EXPECT_EQ(written, s.out);
    int frames = 0, w = 0, h = 0, loops = -1;
    ASSERT_TRUE(webp_animation_info(s.out, frames, w, h, loops, error)) << error;
    EXPECT_EQ(frames, 3);
    EXPECT_EQ(w, 64);
    EXPECT_EQ(h, 48);
    fs::remove_all(dir);
}
