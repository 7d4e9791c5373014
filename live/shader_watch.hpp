// shader_watch.hpp: notices when the artist saves a shader file while the editor runs,
// however their editor writes it: in place, truncate-then-write (VS Code) or
// write-a-temporary-and-rename (vim). It watches the folder with inotify and reacts
// to a closed write (IN_CLOSE_WRITE) or a file renamed into place (IN_MOVED_TO), after
// a short settle for the events that follow; a file still open for writing (only
// IN_MODIFY seen) is left until it is closed or has been quiet for a while. A file
// that is empty or unreadable counts as "not yet" and is tried again. A change is
// reported only when the file's content differs from what was last reported, so a
// save is reported once however many events it makes, and the in-app editor's own
// save (mark_seen) not at all. Where inotify is not available, and as a safety net
// beside it, the folder is also polled (modification time and size, a change counted
// once two polls agree).
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace furlab {

class ShaderWatch {
public:
    // `use_inotify` false: polling only (the fallback, also for tests).
    explicit ShaderWatch(std::filesystem::path dir, bool use_inotify = true);
    ~ShaderWatch();
    ShaderWatch(const ShaderWatch&) = delete;
    ShaderWatch& operator=(const ShaderWatch&) = delete;

    // Call every frame with a steady clock in seconds: the shader files whose content
    // changed and has settled, each once; empty when nothing did.
    std::vector<std::filesystem::path> poll(double now);
    // The file as it is on disk now counts as reported (the in-app editor reloads its
    // own save itself).
    void mark_seen(const std::filesystem::path& file);
    bool uses_inotify() const { return fd_ >= 0; }
    // When the first event of the change last reported arrived (for latency figures).
    double last_event_time() const { return last_event_time_; }

private:
    using Stat = std::pair<std::filesystem::file_time_type, std::uintmax_t>;
    void read_events(double now);
    void poll_stats(double now);
    std::map<std::filesystem::path, Stat> stats() const;

    std::filesystem::path dir_;
    int fd_ = -1;
    std::map<std::filesystem::path, std::string> seen_;  // content last reported
    struct Pending {
        double first_event = 0, last_event = 0;
        bool closed = false;  // a complete write (close or rename) was seen
    };
    std::map<std::filesystem::path, Pending> pending_;
    std::map<std::filesystem::path, Stat> last_stats_, polled_stats_;
    double next_poll_ = 0, last_event_time_ = 0;
};

}  // namespace furlab
