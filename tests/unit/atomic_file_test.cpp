// atomic_file_test.cpp: the one writer with real files: it keeps an existing file's
// mode, follows a symlink and keeps it, refuses a dangling link, a FIFO, a directory
// and a link to a device (changing none of them), and removes the temporaries of a
// process that died mid-write on the next write into the folder, but no live one's.
#include "io/atomic_file.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace furlab;

namespace {

mode_t mode_of(const fs::path& p) {
    struct stat st {};
    EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
    return st.st_mode & 07777;
}

// The pid of a process that has exited and been reaped.
pid_t dead_pid() {
    pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
}

}  // namespace

TEST(AtomicFile, KeepsTheModeOfAnExistingFileAndGivesANewOneTheUmasks) {
    fs::path dir = test::fresh_dir("atomic-mode");
    const fs::path secret = dir / "secret.json";
    std::ofstream(secret) << "{}";
    ASSERT_EQ(::chmod(secret.c_str(), 0600), 0);
    std::string error;
    ASSERT_TRUE(write_file_atomically(secret.string(), "{\"a\":1}", error)) << error;
    EXPECT_EQ(mode_of(secret), 0600u);
    EXPECT_EQ(test::read_all(secret), "{\"a\":1}");

    const mode_t old_mask = ::umask(027);
    ASSERT_TRUE(write_file_atomically((dir / "new.json").string(), "{}", error)) << error;
    ::umask(old_mask);
    EXPECT_EQ(mode_of(dir / "new.json"), 0640u);
}

TEST(AtomicFile, FollowsASymlinkAndKeepsIt) {
    fs::path dir = test::fresh_dir("atomic-link");
    fs::create_directory(dir / "dotfiles");
    std::ofstream(dir / "dotfiles" / "fox.json") << "old";
    fs::create_symlink(dir / "dotfiles" / "fox.json", dir / "fox.json");
    std::string error;
    ASSERT_TRUE(write_file_atomically((dir / "fox.json").string(), "new", error)) << error;
    EXPECT_TRUE(fs::is_symlink(dir / "fox.json"));
    EXPECT_EQ(test::read_all(dir / "dotfiles" / "fox.json"), "new");

    fs::create_symlink(dir / "nowhere.json", dir / "dangling.json");
    EXPECT_FALSE(write_file_atomically((dir / "dangling.json").string(), "x", error));
    EXPECT_NE(error.find("dangling.json: is a symlink to something that does not exist"), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(dir / "nowhere.json"));
}

TEST(AtomicFile, RefusesFifosDirectoriesAndDevicesAndChangesNone) {
    fs::path dir = test::fresh_dir("atomic-special");
    ASSERT_EQ(::mkfifo((dir / "out.png").c_str(), 0600), 0);
    fs::create_directory(dir / "outdir");
    fs::create_symlink("/dev/null", dir / "null.png");
    std::string error;
    EXPECT_FALSE(write_file_atomically((dir / "out.png").string(), "png", error));
    EXPECT_NE(error.find("out.png: is a FIFO, not a regular file"), std::string::npos) << error;
    EXPECT_TRUE(fs::is_fifo(dir / "out.png"));
    EXPECT_FALSE(write_file_atomically((dir / "outdir").string(), "png", error));
    EXPECT_NE(error.find("outdir: is a directory, not a regular file"), std::string::npos) << error;
    EXPECT_FALSE(write_file_atomically((dir / "null.png").string(), "png", error));
    EXPECT_NE(error.find("null.png: is a device, not a regular file"), std::string::npos) << error;
    EXPECT_TRUE(fs::is_symlink(dir / "null.png"));
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left " << e.path();
}

TEST(AtomicFile, TheNextWriteRemovesTheTemporariesOfADeadProcessOnly) {
    fs::path dir = test::fresh_dir("atomic-stale");
    const std::string dead = "look.json.tmp-" + std::to_string(dead_pid()) + "-a1B2c3";
    const std::string alive = "look.json.tmp-" + std::to_string(::getppid()) + "-zZ9y8x";
    const std::string not_ours = "notes.tmp-12-abc";  // not the pattern: six characters after the pid
    for (const std::string& name : {dead, alive, not_ours}) std::ofstream(dir / name) << "half a preset";
    std::string error;
    ASSERT_TRUE(write_file_atomically((dir / "other.json").string(), "{}", error)) << error;
    EXPECT_FALSE(fs::exists(dir / dead)) << "a killed writer's temporary is removed";
    EXPECT_TRUE(fs::exists(dir / alive)) << "a running writer's temporary is left alone";
    EXPECT_TRUE(fs::exists(dir / not_ours));
    EXPECT_EQ(remove_stale_temporaries(dir.string()), 0);
}

TEST(AtomicFile, AKilledWriterLeavesAWholeFileAndItsTemporaryGoesNextTime) {
    fs::path dir = test::fresh_dir("atomic-kill");
    const fs::path target = dir / "big.json";
    std::ofstream(target) << "the old content";
    pid_t pid = ::fork();
    if (pid == 0) {
        std::string error;
        write_file_atomically(target.string(), std::string(256u << 20, 'x'), error);
        ::_exit(0);
    }
    // Killed (SIGKILL skips every clean-up) as soon as its temporary exists.
    const std::string tmp_prefix = "big.json.tmp-" + std::to_string(pid) + "-";
    bool seen = false;
    for (int i = 0; i < 200000 && !seen; ++i) {
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().filename().string().rfind(tmp_prefix, 0) == 0) seen = true;
        if (!seen) ::usleep(100);  // polling for the file, not waiting for a guess
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(seen) << "the writer never made its temporary";
    // Whatever moment it died at, the target is whole: the old content or the new.
    const std::string now = test::read_all(target);
    EXPECT_TRUE(now == "the old content" || now.size() == (256u << 20));
    std::string error;
    ASSERT_TRUE(write_file_atomically((dir / "next.json").string(), "{}", error)) << error;
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "left " << e.path();
}
