// frame_export_test.cpp: the turntable and clip patterns: each bad pattern gets its
// own message (no %d and not .webp, two %d, a %d in the folder, another conversion,
// a .webp with a %d, a folder that does not exist, a frame count or fps out of
// range, a target that is a FIFO or a folder); good ones name their frames as printf
// would, at any width; the progress line estimates
// what is left from the frames so far.
#include "app/cli/frame_export.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sys/stat.h>

using namespace furlab::cli;

namespace {

std::string problem(const std::string& out, int frames = 24, double fps = 24) {
    ExportSettings s;
    s.out = out;
    s.frames = frames;
    s.fps = fps;
    std::string error;
    EXPECT_FALSE(check_export(s, error)) << out;
    return error;
}

}  // namespace

TEST(FrameExport, EachBadPatternSaysWhatIsWrong) {
    const std::string dir = furlab::test::fresh_dir("export-patterns").string();
    EXPECT_NE(problem(dir + "/frame.png").find("needs a %d for the frame number"), std::string::npos);
    EXPECT_NE(problem(dir + "/a-%d-%d.png").find("more than one %d"), std::string::npos);
    EXPECT_NE(problem(dir + "/%d/frame.png").find("the %d goes in the file name"), std::string::npos);
    EXPECT_NE(problem(dir + "/frame-%s.png").find("only %d"), std::string::npos);
    EXPECT_NE(problem(dir + "/frame-%.3f.png").find("only %d"), std::string::npos);
    EXPECT_NE(problem(dir + "/clip-%d.webp").find("takes no %d"), std::string::npos);
    EXPECT_NE(problem(dir + "/nope/frame-%03d.png").find("the folder " + dir + "/nope does not exist"),
              std::string::npos);
    EXPECT_NE(problem(dir + "/f-%d.png", 0).find("--frames 0: expected 1 to 100000"), std::string::npos);
    EXPECT_NE(problem(dir + "/f-%d.png", 100001).find("expected 1 to"), std::string::npos);
    EXPECT_NE(problem(dir + "/f-%d.png", 24, 0).find("--fps"), std::string::npos);
    // The targets themselves, before the first frame is drawn: a FIFO, a folder.
    ASSERT_EQ(::mkfifo((dir + "/pipe.webp").c_str(), 0600), 0);
    EXPECT_NE(problem(dir + "/pipe.webp").find("pipe.webp: is a FIFO, not a regular file"), std::string::npos);
    std::filesystem::create_directory(dir + "/f-023.png");
    EXPECT_NE(problem(dir + "/f-%03d.png").find("f-023.png: is a directory"), std::string::npos);
}

TEST(FrameExport, GoodPatternsNameTheirFrames) {
    const std::string dir = furlab::test::fresh_dir("export-good").string();
    ExportSettings s;
    s.frames = 24;
    std::string error;
    s.out = dir + "/frame-%03d.png";
    EXPECT_EQ(check_export(s, error), ExportKind::png_sequence) << error;
    EXPECT_EQ(frame_file(s.out, 7), dir + "/frame-007.png");
    s.out = dir + "/100%%-%d.png";
    EXPECT_EQ(check_export(s, error), ExportKind::png_sequence) << error;
    EXPECT_EQ(frame_file(s.out, 12), dir + "/100%-12.png");
    s.out = dir + "/turn.webp";
    EXPECT_EQ(check_export(s, error), ExportKind::webp) << error;
    s.out = dir + "/f%99d.png";  // wider than any fixed margin: the whole name, not a cut one
    EXPECT_EQ(check_export(s, error), ExportKind::png_sequence) << error;
    EXPECT_EQ(frame_file(s.out, 3), dir + "/f" + std::string(98, ' ') + "3.png");
    s.out = "relative-%d.png";  // the working directory exists
    EXPECT_EQ(check_export(s, error), ExportKind::png_sequence) << error;
}

TEST(FrameExport, ProgressEstimatesWhatIsLeft) {
    EXPECT_EQ(progress_text(0, 24, 0.0), "frame 0/24");
    EXPECT_EQ(progress_text(12, 24, 3.1), "frame 12/24, 3.1 s left");
    EXPECT_EQ(progress_text(24, 24, 9.0), "frame 24/24, 0.0 s left");
}
