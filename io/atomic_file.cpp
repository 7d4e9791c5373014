// atomic_file.cpp: temporary file, fsync, rename (see header).
#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace furlab {

bool write_file_atomically(const std::string& path, std::string_view bytes, std::string& error,
                           size_t fail_after_bytes) {
    auto fail = [&](const char* what, int fd, const std::string& tmp) {
        error = path + ": " + what + " (" + std::strerror(errno) + ")";
        if (fd >= 0) ::close(fd);
        if (!tmp.empty()) ::unlink(tmp.c_str());
        return false;
    };
    std::string tmp = path + ".tmp-XXXXXX";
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
    // mkstemp makes the file 0600; these files are for sharing.
    fchmod(fd, 0644);
    if (::fsync(fd) != 0) return fail("sync failed", fd, tmp);
    if (::close(fd) != 0) return fail("close failed", -1, tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) return fail("rename failed", -1, tmp);
    return true;
}

}  // namespace furlab
