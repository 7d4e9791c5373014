// export_settings_test.cpp: the editor's export dialog, without GL: its fields are
// refused, each with its own message in the dialog's words, before anything is drawn
// (frames, fps, size out of range; a name without the chosen format's ending; a
// folder that does not exist, or a file where the folder should be); good fields give
// the command line's settings (a turntable of the degrees asked); "~/" is the home
// folder; the default path sits next to the artist's preset or in the home folder;
// and choosing a format moves the path's ending.
#include "app/editor/export_settings.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include <cstdio>
#include <fstream>

using namespace furlab;
using namespace furlab::cli;
namespace fs = std::filesystem;

namespace {

ExportDialogState dialog(const std::string& path, ExportFormat format = ExportFormat::webp) {
    ExportDialogState d;
    d.format = format;
    std::snprintf(d.path, sizeof d.path, "%s", path.c_str());
    return d;
}

std::string refusal(const ExportDialogState& d) {
    ExportKind kind{};
    std::string message;
    const auto s = export_settings_from(d, kind, message);
    EXPECT_EQ(s.has_value(), message.empty()) << message;
    return message;
}

}  // namespace

TEST(ExportSettings, EachBadFieldHasItsOwnMessage) {
    const fs::path dir = test::fresh_dir("export-settings");
    const std::string webp = (dir / "turn.webp").string();
    auto with = [&](auto change) {
        ExportDialogState d = dialog(webp);
        change(d);
        return refusal(d);
    };
    EXPECT_EQ(with([](auto& d) { d.frames = 0; }), "frames: 0 is not 1 to 100000");
    EXPECT_EQ(with([](auto& d) { d.fps = 0; }), "frames per second: more than 0 and at most 240");
    EXPECT_EQ(with([](auto& d) { d.fps = 500; }), "frames per second: more than 0 and at most 240");
    EXPECT_EQ(with([](auto& d) { d.width = 0; }), "size: 0x480 is not 1 to 8192 pixels a side");
    EXPECT_EQ(with([](auto& d) { d.height = 9000; }), "size: 640x9000 is not 1 to 8192 pixels a side");
    EXPECT_EQ(refusal(dialog("")), "file: name the file to write");
    EXPECT_EQ(refusal(dialog((dir / "turn.gif").string())), "file: an animated WebP's name ends in .webp");
    EXPECT_EQ(refusal(dialog((dir / "f.png").string(), ExportFormat::png_sequence)),
              "file: a PNG sequence needs %03d in the name for the frame number (turn-%03d.png)");
    EXPECT_EQ(refusal(dialog(webp, ExportFormat::png_sequence)),
              "file: a PNG sequence needs %03d in the name for the frame number (turn-%03d.png)");
    EXPECT_EQ(refusal(dialog((dir / "f-%d-%d.png").string(), ExportFormat::png_sequence)), "file: has more than one %d");
    EXPECT_EQ(refusal(dialog((dir / "nope" / "turn.webp").string())),
              "file: the folder " + (dir / "nope").string() + " does not exist");
    std::ofstream(dir / "plain") << "x";
    EXPECT_EQ(refusal(dialog((dir / "plain" / "turn.webp").string())),
              "file: " + (dir / "plain").string() + " is not a folder");
    fs::create_directory(dir / "taken.webp");
    EXPECT_EQ(refusal(dialog((dir / "taken.webp").string())), "file: " + (dir / "taken.webp").string() + " is a folder");
    EXPECT_TRUE(fs::is_empty(dir / "taken.webp"));
    fs::remove_all(dir);
}

TEST(ExportSettings, GoodFieldsGiveTheCommandLinesSettings) {
    const fs::path dir = test::fresh_dir("export-settings-good");
    ExportDialogState d = dialog((dir / "f-%03d.png").string(), ExportFormat::png_sequence);
    d.frames = 12;
    d.degrees = 180;
    d.fps = 30;
    ExportKind kind{};
    std::string message;
    const auto s = export_settings_from(d, kind, message);
    ASSERT_TRUE(s) << message;
    EXPECT_EQ(kind, ExportKind::png_sequence);
    EXPECT_EQ(s->frames, 12);
    EXPECT_DOUBLE_EQ(s->fps, 30.0);
    EXPECT_TRUE(s->turntable);
    EXPECT_DOUBLE_EQ(s->degrees, 180.0);
    EXPECT_EQ(s->out, (dir / "f-%03d.png").string());
    ASSERT_TRUE(export_settings_from(dialog((dir / "t.webp").string()), kind, message)) << message;
    EXPECT_EQ(kind, ExportKind::webp);
    EXPECT_TRUE(fs::is_empty(dir)) << "checking writes nothing";
    fs::remove_all(dir);
}

TEST(ExportSettings, HomeAndDefaultPaths) {
    const char* home = std::getenv("HOME");
    ASSERT_TRUE(home && *home);
    EXPECT_EQ(expand_home("~/turn.webp"), std::string(home) + "/turn.webp");
    EXPECT_EQ(expand_home("/tmp/~/turn.webp"), "/tmp/~/turn.webp");
    EXPECT_EQ(expand_home("~x/turn.webp"), "~x/turn.webp");
    EXPECT_EQ(default_export_path("", ExportFormat::webp), "~/furlab-turntable.webp");
    EXPECT_EQ(default_export_path("", ExportFormat::png_sequence), "~/furlab-turntable-%03d.png");
    EXPECT_EQ(default_export_path("/p/q/red-fox.json", ExportFormat::webp), "/p/q/red-fox-turntable.webp");
    // The folder the last export went to comes first while it is a folder.
    const std::string tmp = ::testing::TempDir();
    EXPECT_EQ(default_export_path("/p/q/red-fox.json", ExportFormat::webp, tmp),
              (std::filesystem::path(tmp) / "red-fox-turntable.webp").string());
    EXPECT_EQ(default_export_path("", ExportFormat::webp, tmp), (std::filesystem::path(tmp) / "furlab-turntable.webp").string());
    EXPECT_EQ(default_export_path("/p/q/red-fox.json", ExportFormat::webp, "/no/such/folder/furlab"),
              "/p/q/red-fox-turntable.webp") << "a folder gone since is not offered";
}

TEST(ExportSettings, ChoosingAFormatMovesThePathsEnding) {
    EXPECT_EQ(path_for_format("/a/turn.webp", ExportFormat::png_sequence), "/a/turn-%03d.png");
    EXPECT_EQ(path_for_format("/a/turn-%03d.png", ExportFormat::webp), "/a/turn.webp");
    EXPECT_EQ(path_for_format("/a/turn.png", ExportFormat::webp), "/a/turn.webp");
    EXPECT_EQ(path_for_format("/a/turn", ExportFormat::webp), "/a/turn.webp");
    EXPECT_EQ(path_for_format("/a/turn.webp", ExportFormat::webp), "/a/turn.webp");
}

TEST(ExportSettings, TheCommandLineOfSeveralCoatsSetsEachCoat) {
    // `--coats N`, then each coat's own differences by its path; one coat keeps bare keys.
    ExportKind kind{};
    std::string message;
    const auto s = export_settings_from(dialog((test::fresh_dir("export-coats") / "t.webp").string()), kind, message);
    ASSERT_TRUE(s) << message;
    Look look;
    look.coats[0].length = 0.05f;
    Coat guard = look.coats[0];
    guard.length = 0.2f;
    guard.visible = false;
    look.coats.push_back(guard);
    bool left_out = true;
    const std::string cmd = export_command(*s, look, Camera{}, 64, 48, "", left_out);
    EXPECT_FALSE(left_out);
    EXPECT_NE(cmd.find(" --coats 2 "), std::string::npos) << cmd;
    EXPECT_NE(cmd.find(" --set coats.0.length=0.05 "), std::string::npos) << cmd;
    EXPECT_NE(cmd.find(" --set coats.1.length=0.2 "), std::string::npos) << cmd;
    EXPECT_NE(cmd.find(" --set coats.1.visible=false "), std::string::npos) << cmd;
    look.coats.resize(1);
    const std::string one = export_command(*s, look, Camera{}, 64, 48, "", left_out);
    EXPECT_EQ(one.find("--coats"), std::string::npos) << one;
    EXPECT_NE(one.find(" --set length=0.05 "), std::string::npos) << one;
}
