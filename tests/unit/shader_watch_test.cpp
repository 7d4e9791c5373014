// shader_watch_test.cpp: a save is picked up however the editor writes it (in place,
// truncate-then-write, write-a-temporary-and-rename), each exactly once; a file still
// being written, or truncated and not yet refilled, is never handed over; the in-app
// editor's own save (mark_seen) is not reported; polling works without inotify.
#include "live/shader_watch.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class Watched : public ::testing::Test {
protected:
    void SetUp() override {
        dir = test::fresh_dir(std::string("watch-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        write(dir / "shell.frag", "void main() {}\n");
        write(dir / "notes.txt", "not a shader\n");
    }
    void TearDown() override { fs::remove_all(dir); }

    static void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::trunc) << text; }
    static std::string read(const fs::path& p) { return test::read_all(p); }
    // Polls for `seconds`, collecting every report (with the content at report time).
    static std::vector<std::pair<fs::path, std::string>> run(ShaderWatch& w, double seconds) {
        std::vector<std::pair<fs::path, std::string>> got;
        const double end = now() + seconds;
        while (now() < end) {
            for (const fs::path& p : w.poll(now())) got.emplace_back(p.filename(), read(p));
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        return got;
    }
    fs::path dir;
};

TEST_F(Watched, UsesInotify) {
    ShaderWatch w(dir);
    EXPECT_TRUE(w.uses_inotify());
    EXPECT_TRUE(run(w, 0.05).empty()) << "nothing changed yet";
}

TEST_F(Watched, InPlaceSaveIsReportedOnce) {
    ShaderWatch w(dir);
    write(dir / "shell.frag", "void main() { /* red */ }\n");
    auto got = run(w, 0.3);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].first, "shell.frag");
    EXPECT_TRUE(run(w, 0.1).empty());
}

TEST_F(Watched, RenameSaveIsReportedOnceAndTheTemporaryNever) {
    ShaderWatch w(dir);
    write(dir / "shell.frag.tmp", "void main() { /* renamed */ }\n");
    write(dir / "shell.frag~", "void main() {}\n");  // a backup, as vim leaves it
    fs::rename(dir / "shell.frag.tmp", dir / "shell.frag");
    auto got = run(w, 0.3);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].first, "shell.frag");
    EXPECT_EQ(got[0].second, "void main() { /* renamed */ }\n");
}

TEST_F(Watched, TruncateThenWriteIsReportedOnceWithTheWholeFile) {
    ShaderWatch w(dir);
    // VS Code's way: truncate (the file is empty for a moment), then write.
    int fd = ::open((dir / "shell.frag").c_str(), O_WRONLY | O_TRUNC);
    ASSERT_GE(fd, 0);
    ::close(fd);
    EXPECT_TRUE(run(w, 0.15).empty()) << "an empty file is not yet a save";
    write(dir / "shell.frag", "void main() { /* whole */ }\n");
    auto got = run(w, 0.3);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].second, "void main() { /* whole */ }\n");
}

TEST_F(Watched, HalfWrittenFileIsNeverHandedOver) {
    ShaderWatch w(dir);
    int fd = ::open((dir / "shell.frag").c_str(), O_WRONLY | O_TRUNC);
    ASSERT_GE(fd, 0);
    const std::string first = "void main() {\n", rest = "    /* done */\n}\n";
    ASSERT_EQ(::write(fd, first.data(), first.size()), static_cast<ssize_t>(first.size()));
    EXPECT_TRUE(run(w, 0.4).empty()) << "the file is still open for writing";
    ASSERT_EQ(::write(fd, rest.data(), rest.size()), static_cast<ssize_t>(rest.size()));
    ::close(fd);
    auto got = run(w, 0.3);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].second, first + rest);
}

TEST_F(Watched, SameContentAndOwnSavesAreNotReported) {
    ShaderWatch w(dir);
    write(dir / "shell.frag", "void main() {}\n");  // saved unchanged
    EXPECT_TRUE(run(w, 0.2).empty());
    write(dir / "shell.frag", "void main() { /* in-app */ }\n");
    w.mark_seen(dir / "shell.frag");  // the in-app editor reloads its own save
    EXPECT_TRUE(run(w, 0.2).empty());
}

TEST_F(Watched, OtherFilesAreIgnored) {
    ShaderWatch w(dir);
    write(dir / "notes.txt", "changed\n");
    EXPECT_TRUE(run(w, 0.2).empty());
    write(dir / "extra.glsl", "float f() { return 1.0; }\n");  // a new include
    auto got = run(w, 0.3);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].first, "extra.glsl");
}

TEST_F(Watched, PollingFallbackReportsOnceAfterTheFileSettles) {
    ShaderWatch w(dir, /*use_inotify=*/false);
    EXPECT_FALSE(w.uses_inotify());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a new mtime
    write(dir / "shell.frag", "void main() { /* polled */ }\n");
    auto got = run(w, 0.6);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].second, "void main() { /* polled */ }\n");
}

}  // namespace
