// shader_watch.cpp: inotify on the shader folder with a polling fallback (see header).
#include "live/shader_watch.hpp"

#include "io/file_read.hpp"
#include "renderer/shader_files.hpp"

#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>

namespace furlab {

namespace {

// After a closed write or a rename, further events within this long belong to the same
// save (an editor that writes a backup, then renames, then touches).
constexpr double kSettleClosed = 0.005;
// A file written without being closed (only IN_MODIFY seen: still open, or written
// through a mapping) is taken once it has been quiet this long.
constexpr double kSettleOpen = 2.0;
// A file that read empty or failed is tried again after this long.
constexpr double kRetry = 0.05;
// Polling: fast without inotify, a slow safety net with it.
constexpr double kPollFallback = 0.1, kPollSafety = 1.0;

// Through the one reader: a FIFO or a device dropped into the folder is skipped, not
// waited on or read without end.
bool read_content(const std::filesystem::path& p, std::string& out) {
    std::string error;
    auto text = read_file(p, kMaxShaderBytes, error);
    if (!text) return false;
    out = std::move(*text);
    return true;
}

}  // namespace

ShaderWatch::ShaderWatch(std::filesystem::path dir, bool use_inotify) : dir_(std::move(dir)) {
    if (use_inotify) {
        fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
        if (fd_ >= 0 &&
            inotify_add_watch(fd_, dir_.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_MODIFY | IN_CREATE) < 0) {
            close(fd_);
            fd_ = -1;
        }
    }
    last_stats_ = stats();
    polled_stats_ = last_stats_;
    for (const auto& [path, stat] : last_stats_) {
        std::string text;
        if (read_content(path, text)) seen_[path] = std::move(text);
    }
}

ShaderWatch::~ShaderWatch() {
    if (fd_ >= 0) close(fd_);
}

std::map<std::filesystem::path, ShaderWatch::Stat> ShaderWatch::stats() const {
    std::map<std::filesystem::path, Stat> s;
    for (const std::filesystem::path& file : list_shader_files(dir_)) {
        std::error_code e1, e2;
        auto t = std::filesystem::last_write_time(file, e1);
        auto n = std::filesystem::file_size(file, e2);
        if (!e1 && !e2) s[file] = {t, n};
    }
    return s;
}

void ShaderWatch::read_events(double now) {
    if (fd_ < 0) return;
    alignas(inotify_event) char buf[8192];
    for (;;) {
        ssize_t n = read(fd_, buf, sizeof buf);
        if (n <= 0) break;  // EAGAIN: no more events now
        for (char* p = buf; p < buf + n;) {
            auto* ev = reinterpret_cast<inotify_event*>(p);
            p += sizeof(inotify_event) + ev->len;
            if (ev->len == 0) continue;
            std::filesystem::path file = dir_ / ev->name;
            if (!is_shader_file(file)) continue;  // temporaries, backups, swap files
            auto [it, fresh] = pending_.try_emplace(file);
            Pending& pend = it->second;
            if (fresh) pend.first_event = now;
            pend.last_event = now;
            if (ev->mask & (IN_CLOSE_WRITE | IN_MOVED_TO)) pend.closed = true;
        }
    }
}

void ShaderWatch::poll_stats(double now) {
    if (now < next_poll_) return;
    next_poll_ = now + (fd_ >= 0 ? kPollSafety : kPollFallback);
    auto s = stats();
    // A file whose stat changed and then held still for one poll is a candidate; the
    // content comparison decides whether it really changed.
    for (const auto& [path, stat] : s) {
        auto last = last_stats_.find(path);
        auto prev = polled_stats_.find(path);
        bool changed = last == last_stats_.end() || last->second != stat;
        bool stable = prev != polled_stats_.end() && prev->second == stat;
        // A file inotify already follows is left to it (it may still be open).
        if (changed && stable && !pending_.count(path)) {
            Pending& pend = pending_[path];
            pend.first_event = pend.last_event = now - kSettleClosed;
            pend.closed = true;
            last_stats_[path] = stat;
        }
    }
    polled_stats_ = std::move(s);
}

std::vector<std::filesystem::path> ShaderWatch::poll(double now) {
    read_events(now);
    poll_stats(now);
    std::vector<std::filesystem::path> changed;
    for (auto it = pending_.begin(); it != pending_.end();) {
        const auto& [path, pend] = *it;
        double settle = pend.closed ? kSettleClosed : kSettleOpen;
        if (now - pend.last_event < settle) {
            ++it;
            continue;
        }
        std::string text;
        if (!read_content(path, text) || text.empty()) {
            // Not yet (truncated, or mid-rename): try again shortly, unless it is gone.
            std::error_code ec;
            if (!std::filesystem::exists(path, ec)) {
                it = pending_.erase(it);
                continue;
            }
            it->second.last_event = now + kRetry - settle;
            ++it;
            continue;
        }
        auto seen = seen_.find(path);
        if (seen == seen_.end() || seen->second != text) {
            seen_[path] = std::move(text);
            changed.push_back(path);
            last_event_time_ = pend.first_event;
        }
        std::error_code e1, e2;
        auto t = std::filesystem::last_write_time(path, e1);
        auto n = std::filesystem::file_size(path, e2);
        if (!e1 && !e2) last_stats_[path] = {t, n};
        it = pending_.erase(it);
    }
    return changed;
}

void ShaderWatch::mark_seen(const std::filesystem::path& file) {
    std::string text;
    if (read_content(file, text)) seen_[file] = std::move(text);
    std::error_code e1, e2;
    auto t = std::filesystem::last_write_time(file, e1);
    auto n = std::filesystem::file_size(file, e2);
    if (!e1 && !e2) last_stats_[file] = polled_stats_[file] = {t, n};
}

}  // namespace furlab
