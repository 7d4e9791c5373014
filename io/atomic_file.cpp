// atomic_file.cpp: target checks, temporary file, fsync, rename, stale clean-up (see
// header).
#include "io/atomic_file.hpp"

#include "io/file_read.hpp"
#include "io/printable.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace furlab {
namespace {

constexpr std::string_view kTmpMark = ".tmp-";

// The pid in "<name>.tmp-<pid>-XXXXXX", or 0 if `name` is not one of ours.
long temporary_pid(std::string_view name) {
    const size_t at = name.rfind(kTmpMark);
    if (at == std::string_view::npos || at == 0) return 0;
    std::string_view rest = name.substr(at + kTmpMark.size());
    const size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string_view::npos || rest.size() - dash - 1 != 6) return 0;
    long pid = 0;
    for (char c : rest.substr(0, dash)) {
        if (c < '0' || c > '9' || pid > 100000000) return 0;
        pid = pid * 10 + (c - '0');
    }
    return pid;
}

bool process_gone(long pid) { return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

mode_t new_file_mode() {
    // umask can only be read by setting it; furlab writes from one thread at a time.
    const mode_t mask = ::umask(022);
    ::umask(mask);
    return 0666 & ~mask;
}

}  // namespace

int remove_stale_temporaries(const std::string& dir) {
    DIR* d = ::opendir(dir.empty() ? "." : dir.c_str());
    if (!d) return 0;
    int removed = 0;
    while (dirent* e = ::readdir(d)) {
        const long pid = temporary_pid(e->d_name);
        if (pid <= 0 || pid == ::getpid() || !process_gone(pid)) continue;
        const std::string file = (dir.empty() ? std::string() : dir + "/") + e->d_name;
        struct stat st {};
        if (::lstat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == ::geteuid() &&
            ::unlink(file.c_str()) == 0)
            ++removed;
    }
    ::closedir(d);
    return removed;
}

namespace {

// Where the bytes for `path` go (the file itself, or what a symlink points to) and
// the mode they get; false with `error` when that is no place to write.
bool resolve_target(const std::string& path, std::string& target, mode_t& mode, std::string& error) {
    namespace fs = std::filesystem;
    target = path;
    struct stat lst {};
    if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) {
        std::error_code ec;
        fs::path resolved = fs::canonical(path, ec);
        if (ec) {
            error = printable(path) + ": is a symlink to something that does not exist; not written";
            return false;
        }
        target = resolved.string();
    }
    mode = new_file_mode();
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode)) {
            error = printable(path) + ": is " + special_file_kind(target) + ", not a regular file; not written";
            return false;
        }
        mode = st.st_mode & 07777;
        return true;
    }
    const fs::path dir = fs::path(target).parent_path();
    std::error_code ec;
    if (!dir.empty() && !fs::is_directory(dir, ec)) {
        error = path + ": the folder " + dir.string() + " does not exist; not written";
        return false;
    }
    return true;
}

}  // namespace

bool check_write_target(const std::string& path, std::string& error) {
    std::string target;
    mode_t mode = 0;
    return resolve_target(path, target, mode, error);
}

bool write_file_atomically(const std::string& path, std::string_view bytes, std::string& error,
                           size_t fail_after_bytes) {
    namespace fs = std::filesystem;
    std::string target;
    mode_t mode = 0;
    if (!resolve_target(path, target, mode, error)) return false;
    auto fail = [&](const char* what, int fd, const std::string& tmp) {
        error = printable(path) + ": " + what + " (" + std::strerror(errno) + ")";
        if (fd >= 0) ::close(fd);
        if (!tmp.empty()) ::unlink(tmp.c_str());
        return false;
    };
    const std::string dir = fs::path(target).parent_path().string();
    remove_stale_temporaries(dir);
    std::string tmp = target + std::string(kTmpMark) + std::to_string(::getpid()) + "-XXXXXX";
    int fd = mkstemp(tmp.data());
    if (fd < 0) return fail("cannot create a temporary file beside it", -1, "");
    size_t done = 0;
    while (done < bytes.size()) {
        size_t chunk = bytes.size() - done;
        if (done + chunk > fail_after_bytes) chunk = fail_after_bytes > done ? fail_after_bytes - done : 0;
        if (chunk == 0) {
            errno = EIO;
            return fail("write failed", fd, tmp);
        }
        ssize_t n = ::write(fd, bytes.data() + done, chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return fail("write failed", fd, tmp);
        done += static_cast<size_t>(n);
    }
    // mkstemp makes the file 0600: give it the mode the target had (or a new file's).
    if (::fchmod(fd, mode) != 0) return fail("cannot set the file's mode", fd, tmp);
    if (::fsync(fd) != 0) return fail("sync failed", fd, tmp);
    if (::close(fd) != 0) return fail("close failed", -1, tmp);
    if (std::rename(tmp.c_str(), target.c_str()) != 0) return fail("rename failed", -1, tmp);
    return true;
}

}  // namespace furlab
