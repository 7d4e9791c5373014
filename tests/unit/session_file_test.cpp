// session_file_test.cpp: session.json and autosave.json without a window: a state
// written is the state read (look, saved look, preset name and file, camera); the
// write is atomic (no temporary left, a failed write keeps the old file); a file that
// is not one of ours is an error naming it; and the autosave is written only while
// the look is unsaved, at most once per period, only when it changed, and is to be
// removed once the look is saved again. Values are checked when read: a camera value
// that could not be used gives the default camera and a warning naming it, and the
// recent models are at most 20, non-paths left out, with a warning when cut.
#include "app/editor/session_file.hpp"
#include "io/atomic_file.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {
SessionState sample() {
    SessionState s;
    s.look = default_params();
    s.look.coats[0].length = 0.321f;
    s.saved = default_params();
    s.preset_name = "My fox";
    s.preset_path = "/somewhere/my-fox.json";
    s.export_folder = "/somewhere/renders";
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
    std::vector<std::string> w;
    ASSERT_TRUE(save_session_file(file, sample(), e)) << e;
    std::optional<SessionState> s = load_session_file(file, e, w);
    ASSERT_TRUE(s) << e;
    EXPECT_FLOAT_EQ(s->look.coats[0].length, 0.321f);
    EXPECT_TRUE(equal_as_saved(s->saved, default_params()));
    EXPECT_FALSE(equal_as_saved(s->look, s->saved));
    EXPECT_EQ(s->preset_name, "My fox");
    EXPECT_EQ(s->preset_path, "/somewhere/my-fox.json");
    EXPECT_EQ(s->export_folder, "/somewhere/renders");
    EXPECT_FLOAT_EQ(s->camera.yaw, 1.25f);
    EXPECT_FLOAT_EQ(s->camera.pitch, -0.5f);
    EXPECT_FLOAT_EQ(s->camera.distance, 4.5f);
    EXPECT_FLOAT_EQ(s->camera.target.y, -0.2f);
    EXPECT_GT(s->written_at, 0.0);
    EXPECT_TRUE(w.empty()) << w[0];
    for (const auto& f : fs::directory_iterator(dir))
        EXPECT_EQ(f.path().filename(), "autosave.json") << "left " << f.path();
    fs::remove_all(dir);
}

TEST(SessionFile, AMissingFileIsNoErrorAndABadOneNamesItself) {
    const fs::path dir = test::fresh_dir("session-bad");
    std::string e;
    std::vector<std::string> w;
    EXPECT_FALSE(load_session_file(dir / "none.json", e, w));
    EXPECT_EQ(e, "");
    for (const std::string& text : {std::string("not json"), std::string("[1,2]"),
                                    std::string(R"({"format":"furlab-preset"})"),
                                    std::string(R"({"format":"furlab-session","camera":{}})")}) {
        std::ofstream(dir / "bad.json", std::ios::trunc) << text;
        EXPECT_FALSE(load_session_file(dir / "bad.json", e, w)) << text;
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
    std::vector<std::string> w;
    ASSERT_TRUE(save_session_file(file, sample(), e)) << e;
    SessionState other = sample();
    other.look.coats[0].length = 0.9f;
    EXPECT_FALSE(write_file_atomically(file.string(), session_to_json(other), e, /*fail_after_bytes=*/10));
    std::optional<SessionState> s = load_session_file(file, e, w);
    ASSERT_TRUE(s) << e;
    EXPECT_FLOAT_EQ(s->look.coats[0].length, 0.321f);
    fs::remove_all(dir);
}

TEST(Autosaver, WritesOnlyChangedUnsavedLooksAtMostOncePerPeriod) {
    Autosaver a(3.0);
    Look saved = default_params(), look = saved;
    EXPECT_EQ(a.step(0.0, look, saved), Autosaver::nothing) << "a saved look needs no autosave";
    look.coats[0].length = 0.5f;
    ASSERT_EQ(a.step(0.0, look, saved), Autosaver::write);
    a.done(Autosaver::write, 0.0, look);
    EXPECT_EQ(a.step(10.0, look, saved), Autosaver::nothing) << "unchanged since the autosave";
    look.coats[0].length = 0.6f;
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
    std::vector<std::string> w;
    ASSERT_TRUE(save_recent_models(d / "recent_models.json", paths, e)) << e;
    EXPECT_EQ(load_recent_models(d / "recent_models.json", e, w), paths);
    EXPECT_TRUE(e.empty()) << e;
    EXPECT_TRUE(load_recent_models(d / "none.json", e, w).empty());
    EXPECT_TRUE(e.empty()) << e;
    std::ofstream(d / "bad.json") << "{\"format\": \"furlab-session\"}";
    EXPECT_TRUE(load_recent_models(d / "bad.json", e, w).empty());
    EXPECT_NE(e.find("not a furlab list of recent models"), std::string::npos) << e;
    EXPECT_EQ(recent_models_from_json(R"({"format":"furlab-recent-models","models":["/a.obj", 3, ""]})", e, w),
              std::vector<std::string>{"/a.obj"});
}

namespace {
// sample()'s session text with camera/`key` (a JSON pointer below /camera) set to `value`,
// or removed when `value` is discarded.
std::string with_camera(const std::string& key, const nlohmann::json& value) {
    nlohmann::json j = nlohmann::json::parse(session_to_json(sample()));
    const nlohmann::json::json_pointer at("/camera/" + key);
    if (value.is_discarded()) j.at(at.parent_pointer()).erase(at.back());
    else j[at] = value;
    return j.dump();
}
}  // namespace

TEST(SessionFile, ABadCameraValueGivesTheDefaultCameraAndSaysWhich) {
    const nlohmann::json missing(nlohmann::json::value_t::discarded);
    const struct {
        std::string key;
        nlohmann::json value;
        std::string said;
    } cases[] = {
        {"distance", 0, "camera/distance: 0 refused"},
        {"distance", -4.5, "camera/distance: -4.5 refused"},
        {"distance", 1e300, "camera/distance: 1e+300 refused"},
        {"distance", nullptr, "camera/distance: null refused"},  // how a NaN is written
        {"distance", "far", "camera/distance: \"far\" refused"},
        {"distance", missing, "camera/distance: missing"},
        {"yaw", 1e5, "camera/yaw: 100000.0 refused"},
        {"pitch", 1.6, "camera/pitch: 1.6 refused"},
        {"pitch", -2, "camera/pitch: -2 refused"},
        {"target", nlohmann::json::array({0, 1e300, 0}), "camera/target/1: 1e+300 refused"},
        {"target", nlohmann::json::array({0, nullptr, 0}), "camera/target/1: null refused"},
        {"target", nlohmann::json::array({0, 1}), "camera/target: [0,1] refused"},
        {"target", "origin", "camera/target: \"origin\" refused"},
    };
    for (const auto& c : cases) {
        std::string e;
        std::vector<std::string> w;
        std::optional<SessionState> s = session_from_json(with_camera(c.key, c.value), e, w);
        ASSERT_TRUE(s) << c.said << ": " << e;
        EXPECT_EQ(s->camera, Camera{}) << c.said;
        EXPECT_FLOAT_EQ(s->look.coats[0].length, 0.321f) << "the rest of the session is taken: " << c.said;
        EXPECT_EQ(s->preset_name, "My fox");
        ASSERT_EQ(w.size(), 1u) << c.said;
        EXPECT_EQ(w[0].rfind(c.said, 0), 0u) << w[0];
        EXPECT_NE(w[0].find("; the default camera is used"), std::string::npos) << w[0];
    }
    // No camera at all: the same.
    nlohmann::json j = nlohmann::json::parse(session_to_json(sample()));
    j.erase("camera");
    std::string e;
    std::vector<std::string> w;
    std::optional<SessionState> s = session_from_json(j.dump(), e, w);
    ASSERT_TRUE(s) << e;
    EXPECT_EQ(s->camera, Camera{});
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0], "camera: missing; the default camera is used");
    // The editor's own limits are well inside: kept as they are.
    w.clear();
    s = session_from_json(with_camera("pitch", 1.5), e, w);
    ASSERT_TRUE(s) << e;
    EXPECT_FLOAT_EQ(s->camera.pitch, 1.5f);
    EXPECT_TRUE(w.empty()) << w[0];
    s = session_from_json(with_camera("distance", 50), e, w);
    ASSERT_TRUE(s) << e;
    EXPECT_FLOAT_EQ(s->camera.distance, 50.0f);
    EXPECT_TRUE(w.empty()) << w[0];
    // A file refused whole (no look) says why once, and warns of nothing.
    j = nlohmann::json::parse(with_camera("distance", 0));
    j.erase("look");
    EXPECT_FALSE(session_from_json(j.dump(), e, w));
    EXPECT_TRUE(w.empty()) << w[0];
}

// The way a NaN reaches the file: the editor's own camera, written and read back.
TEST(SessionFile, ANaNCameraWrittenIsRefusedWhenReadNamingTheFile) {
    const fs::path dir = test::fresh_dir("session-nan");
    SessionState bad = sample();
    bad.camera.distance = std::nanf("");
    std::string e;
    std::vector<std::string> w;
    ASSERT_TRUE(save_session_file(dir / "session.json", bad, e)) << e;
    std::optional<SessionState> s = load_session_file(dir / "session.json", e, w);
    ASSERT_TRUE(s) << e;
    EXPECT_EQ(s->camera, Camera{});
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].rfind((dir / "session.json").string() + ": camera/distance: null refused", 0), 0u) << w[0];
    fs::remove_all(dir);
}

// At most 20 recent models, written and read; entries that are not paths are left out;
// each cut is a warning naming the file.
TEST(SessionFile, RecentModelsAreAtMostTwentyWithAWarningWhenCut) {
    const fs::path d = test::fresh_dir("recent-many");
    std::vector<std::string> many;
    for (int i = 0; i < 25; ++i) many.push_back("/m/" + std::to_string(i) + ".obj");
    std::string e;
    std::vector<std::string> w;
    ASSERT_TRUE(save_recent_models(d / "recent_models.json", many, e)) << e;
    std::vector<std::string> back = load_recent_models(d / "recent_models.json", e, w);
    EXPECT_EQ(back, std::vector<std::string>(many.begin(), many.begin() + 20)) << "written: the first 20";
    EXPECT_TRUE(w.empty()) << w[0];

    nlohmann::json j = {{"format", "furlab-recent-models"}, {"models", many}};
    nlohmann::json& models = j["models"];
    for (const nlohmann::json& odd : {nlohmann::json(nullptr), nlohmann::json(7), nlohmann::json::array({"/x.obj"})})
        models.insert(models.begin() + 1, odd);
    std::ofstream(d / "hand-made.json") << j.dump();
    back = load_recent_models(d / "hand-made.json", e, w);
    EXPECT_TRUE(e.empty()) << e;
    ASSERT_EQ(back.size(), 20u);
    EXPECT_EQ(back[0], "/m/0.obj");
    EXPECT_EQ(back[1], "/m/1.obj");
    EXPECT_EQ(back[19], "/m/19.obj");
    ASSERT_EQ(w.size(), 2u) << ::testing::PrintToString(w);
    EXPECT_EQ(w[0], (d / "hand-made.json").string() + ": models: 3 entries that are not paths left out");
    EXPECT_EQ(w[1], (d / "hand-made.json").string() + ": models: 5 entries past the first 20 left out");
    fs::remove_all(d);
}
