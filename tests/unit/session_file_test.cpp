// session_file_test.cpp: session.json and autosave.json without a window: a state
// written is the state read (look, saved look, preset name and file, camera); the
// write is atomic (no temporary left, a failed write keeps the old file); a file that
// is not one of ours is an error naming it; and the autosave is written only while
// the look is unsaved, at most once per period, only when it changed, and is to be
// removed once the look is saved again.
#include "app/editor/session_file.hpp"
#include "io/atomic_file.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {
SessionState sample() {
    SessionState s;
    s.look = default_params();
    s.look.length = 0.321f;
    s.saved = default_params();
    s.preset_name = "My fox";
    s.preset_path = "/somewhere/my-fox.json";
    s.camera.yaw = 1.25f;
    s.camera.pitch = -0.5f;
    s.camera.distance = 4.5f;
    s.camera.target = glm::vec3(0.1f, -0.2f, 0.3f);
    return s;
}
}  // namespace

TEST(SessionFile, WhatIsWrittenIsRead) {
    const fs::path dir = test::fresh_dir("session-file");
    const fs::path file = dir / "autosave.json";
    std::string e;
    ASSERT_TRUE(save_session_file(file, sample(), e)) << e;
    std::optional<SessionState> s = load_session_file(file, e);
    ASSERT_TRUE(s) << e;
    EXPECT_FLOAT_EQ(s->look.length, 0.321f);
    EXPECT_TRUE(equal_as_saved(s->saved, default_params()));
    EXPECT_FALSE(equal_as_saved(s->look, s->saved));
    EXPECT_EQ(s->preset_name, "My fox");
    EXPECT_EQ(s->preset_path, "/somewhere/my-fox.json");
    EXPECT_FLOAT_EQ(s->camera.yaw, 1.25f);
    EXPECT_FLOAT_EQ(s->camera.pitch, -0.5f);
    EXPECT_FLOAT_EQ(s->camera.distance, 4.5f);
    EXPECT_FLOAT_EQ(s->camera.target.y, -0.2f);
    EXPECT_GT(s->written_at, 0.0);
    for (const auto& f : fs::directory_iterator(dir))
        EXPECT_EQ(f.path().filename(), "autosave.json") << "left " << f.path();
    fs::remove_all(dir);
}

TEST(SessionFile, AMissingFileIsNoErrorAndABadOneNamesItself) {
    const fs::path dir = test::fresh_dir("session-bad");
    std::string e;
    EXPECT_FALSE(load_session_file(dir / "none.json", e));
    EXPECT_EQ(e, "");
    for (const std::string& text : {std::string("not json"), std::string("[1,2]"),
                                    std::string(R"({"format":"furlab-preset"})"),
                                    std::string(R"({"format":"furlab-session","camera":{}})")}) {
        std::ofstream(dir / "bad.json", std::ios::trunc) << text;
        EXPECT_FALSE(load_session_file(dir / "bad.json", e)) << text;
        EXPECT_NE(e.find((dir / "bad.json").string()), std::string::npos) << text << ": " << e;
    }
    fs::remove_all(dir);
}

// A write of the session's text that fails halfway (as a crash mid-write would)
// leaves the previous autosave whole.
TEST(SessionFile, AFailedWriteKeepsThePreviousFile) {
    const fs::path dir = test::fresh_dir("session-atomic");
    const fs::path file = dir / "autosave.json";
    std::string e;
    ASSERT_TRUE(save_session_file(file, sample(), e)) << e;
    SessionState other = sample();
    other.look.length = 0.9f;
    EXPECT_FALSE(write_file_atomically(file.string(), session_to_json(other), e, /*fail_after_bytes=*/10));
    std::optional<SessionState> s = load_session_file(file, e);
    ASSERT_TRUE(s) << e;
    EXPECT_FLOAT_EQ(s->look.length, 0.321f);
    fs::remove_all(dir);
}

TEST(Autosaver, WritesOnlyChangedUnsavedLooksAtMostOncePerPeriod) {
    Autosaver a(3.0);
    FurParams saved = default_params(), look = saved;
    EXPECT_EQ(a.step(0.0, look, saved), Autosaver::nothing) << "a saved look needs no autosave";
    look.length = 0.5f;
    ASSERT_EQ(a.step(0.0, look, saved), Autosaver::write);
    a.done(Autosaver::write, 0.0, look);
    EXPECT_EQ(a.step(10.0, look, saved), Autosaver::nothing) << "unchanged since the autosave";
    look.length = 0.6f;
    EXPECT_EQ(a.step(1.0, look, saved), Autosaver::nothing) << "within the period";
    ASSERT_EQ(a.step(3.5, look, saved), Autosaver::write);
    a.done(Autosaver::write, 3.5, look);
    saved = look;  // saved to its preset
    ASSERT_EQ(a.step(4.0, look, saved), Autosaver::remove);
    a.done(Autosaver::remove, 4.0, look);
    EXPECT_EQ(a.step(20.0, look, saved), Autosaver::nothing);
}

// The browser's recent models: kept in recent_models.json beside the session, a list
// that comes back as written; a missing file is none, a broken one none with a reason.
TEST(SessionFile, RecentModelsRoundTripAndBadFilesAreNone) {
    const fs::path d = test::fresh_dir("recent-models");
    const std::vector<std::string> paths = {"/m/fox.obj", "/m/bear.glb"};
    std::string e;
    ASSERT_TRUE(save_recent_models(d / "recent_models.json", paths, e)) << e;
    EXPECT_EQ(load_recent_models(d / "recent_models.json", e), paths);
    EXPECT_TRUE(e.empty()) << e;
    EXPECT_TRUE(load_recent_models(d / "none.json", e).empty());
    EXPECT_TRUE(e.empty()) << e;
    std::ofstream(d / "bad.json") << "{\"format\": \"furlab-session\"}";
    EXPECT_TRUE(load_recent_models(d / "bad.json", e).empty());
    EXPECT_NE(e.find("not a furlab list of recent models"), std::string::npos) << e;
    EXPECT_EQ(recent_models_from_json(R"({"format":"furlab-recent-models","models":["/a.obj", 3, ""]})", e),
              std::vector<std::string>{"/a.obj"});
}
