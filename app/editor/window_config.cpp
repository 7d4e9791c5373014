// window_config.cpp: reads and writes window.json (see header).
#include "app/editor/window_config.hpp"

#include "io/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace furlab {

namespace {

// The file's bytes, or why it is not used. Opened without blocking and checked with
// fstat on the open descriptor, so a FIFO (or a file swapped for one after a check by
// name) is never waited on. `absent` is set when there is no such file at all.
bool read_small_regular_file(const std::filesystem::path& file, std::string& bytes, std::string& why, bool& absent) {
    absent = false;
    const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        absent = errno == ENOENT;
        why = std::string("cannot be read (") + std::strerror(errno) + ")";
        return false;
    }
    struct stat st {};
    bool ok = false;
    if (::fstat(fd, &st) != 0) why = std::string("cannot be read (") + std::strerror(errno) + ")";
    else if (!S_ISREG(st.st_mode)) why = "is not a regular file";
    else if (static_cast<std::size_t>(st.st_size) > kMaxWindowConfigBytes)
        why = "is larger than " + std::to_string(kMaxWindowConfigBytes / 1024) + " KiB";
    else ok = true;
    // Read at most one byte past the cap, in case the file grew since fstat.
    char buf[4096];
    while (ok && bytes.size() <= kMaxWindowConfigBytes) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            why = std::string("cannot be read (") + std::strerror(errno) + ")";
            ok = false;
        }
        if (n <= 0) break;
        bytes.append(buf, static_cast<std::size_t>(n));
    }
    if (ok && bytes.size() > kMaxWindowConfigBytes) {
        why = "is larger than " + std::to_string(kMaxWindowConfigBytes / 1024) + " KiB";
        ok = false;
    }
    ::close(fd);
    return ok;
}

// One side from the object: absent keeps `fallback`; a number is rounded and clamped;
// anything else makes the whole file unusable.
bool read_side(const nlohmann::json& j, const char* key, int lo, int& side, std::string& why) {
    auto it = j.find(key);
    if (it == j.end()) return true;
    if (!it->is_number()) {
        why = std::string("has a '") + key + "' that is not a number";
        return false;
    }
    const double v = std::clamp(it->get<double>(), static_cast<double>(lo), 8192.0);
    side = static_cast<int>(std::lround(v));
    return true;
}

}  // namespace

WindowConfig load_window_config(const std::filesystem::path& file, std::ostream& warn) {
    const WindowConfig defaults;
    std::string bytes, why;
    bool absent = false;
    if (read_small_regular_file(file, bytes, why, absent)) {
        const nlohmann::json j = nlohmann::json::parse(bytes, nullptr, false);
        WindowConfig c;
        if (j.is_discarded()) why = "is not valid JSON";
        else if (!j.is_object()) why = "is not a JSON object";
        else if (read_side(j, "width", 320, c.width, why) && read_side(j, "height", 240, c.height, why)) return c;
    } else if (absent) {
        return defaults;
    }
    warn << "furlab: warning: " << file.string() << " " << why << "; using the default window size\n";
    return defaults;
}

bool save_window_config(const std::filesystem::path& file, const WindowConfig& config, std::string& error) {
    const nlohmann::json j{{"width", config.width}, {"height", config.height}};
    return write_file_atomically(file.string(), j.dump(2) + "\n", error);
}

}  // namespace furlab
