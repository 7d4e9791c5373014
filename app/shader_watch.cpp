// shader_watch.cpp: polling the shader folder (see header).
#include "app/shader_watch.hpp"

namespace furlab {

namespace {
constexpr double kPollSeconds = 0.1;
}

ShaderWatch::ShaderWatch(std::filesystem::path dir) : dir_(std::move(dir)) { last_ = snapshot(); }

ShaderWatch::Snapshot ShaderWatch::snapshot() const {
    Snapshot s;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
        const auto ext = e.path().extension();
        if (ext != ".vert" && ext != ".frag" && ext != ".glsl") continue;
        std::error_code e1, e2;
        auto t = std::filesystem::last_write_time(e.path(), e1);
        auto n = std::filesystem::file_size(e.path(), e2);
        if (!e1 && !e2) s[e.path()] = {t, n};
    }
    return s;
}

bool ShaderWatch::changed(double now) {
    if (now < next_poll_) return false;
    next_poll_ = now + kPollSeconds;
    Snapshot s = snapshot();
    if (!waiting_) {
        if (s == last_) return false;
        pending_ = std::move(s);
        waiting_ = true;
        return false;
    }
    // Settled when the next poll sees the same files; otherwise keep waiting.
    if (s != pending_) {
        pending_ = std::move(s);
        return false;
    }
    waiting_ = false;
    last_ = std::move(pending_);
    return true;
}

}  // namespace furlab
