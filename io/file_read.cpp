// file_read.cpp: the non-blocking, size-capped, regular-files-only reader (see header).
#include "io/file_read.hpp"
#include "io/printable.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace furlab {
namespace {

std::string kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
    if (S_ISSOCK(mode)) return "a socket";
    if (!S_ISREG(mode)) return "not a regular file";
    return {};
}

// Closes the descriptor on every way out.
struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::string special_file_kind(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};
    return kind_of(st.st_mode);
}

std::optional<std::string> read_file(const std::filesystem::path& path, size_t max_bytes, std::string& error) {
    // Escaped: the name goes into messages that reach a terminal or the status line.
    const std::string name = printable(path.string());
    // O_NONBLOCK: opening a FIFO with no writer would otherwise wait for one forever.
    Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (f.fd < 0) {
        error = name + ": cannot open (" + std::strerror(errno) + ")";
        return std::nullopt;
    }
    struct stat st {};
    if (::fstat(f.fd, &st) != 0) {
        error = name + ": cannot read (" + std::strerror(errno) + ")";
        return std::nullopt;
    }
    if (std::string kind = kind_of(st.st_mode); !kind.empty()) {
        error = name + ": is " + kind + ", not a regular file";
        return std::nullopt;
    }
    if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
        error = name + ": too large (" + std::to_string(st.st_size) + " bytes, at most " + std::to_string(max_bytes) +
                ")";
        return std::nullopt;
    }
    // Read to the cap plus one byte: a file that grew since fstat is caught too.
    std::string out;
    out.resize(static_cast<size_t>(st.st_size) + 1);
    size_t got = 0;
    for (;;) {
        if (got == out.size()) {
            if (out.size() > max_bytes) break;
            out.resize(std::min(out.size() * 2, max_bytes + 1));
        }
        const ssize_t n = ::read(f.fd, out.data() + got, out.size() - got);
        if (n < 0) {
            if (errno == EINTR) continue;
            error = name + ": read error (" + std::strerror(errno) + ")";
            return std::nullopt;
        }
        if (n == 0) break;
        got += static_cast<size_t>(n);
    }
    if (got > max_bytes) {
        error = name + ": too large (more than " + std::to_string(max_bytes) + " bytes)";
        return std::nullopt;
    }
    out.resize(got);
    return out;
}

std::optional<std::string> read_text(const std::filesystem::path& path, size_t max_bytes, std::string& error) {
    auto bytes = read_file(path, max_bytes, error);
    if (!bytes) return std::nullopt;
    if (size_t nul = bytes->find('\0'); nul != std::string::npos) {
        error = printable(path.string()) + ": contains a NUL byte (at byte " + std::to_string(nul) + "): not a text file";
        return std::nullopt;
    }
    return bytes;
}

}  // namespace furlab
