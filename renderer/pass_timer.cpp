// pass_timer.cpp: the ring of GL timer queries of pass_timer.hpp.
#include "renderer/pass_timer.hpp"

namespace furlab {

PassTimer::~PassTimer() {
    for (Frame& f : ring_)
        if (!f.queries.empty()) glDeleteQueries(static_cast<GLsizei>(f.queries.size()), f.queries.data());
}

void PassTimer::begin_frame() {
    in_frame_ = enabled_;
    if (!in_frame_) return;
    // The slot to fill: its last frame is read first if it never was (a frame that
    // waited three frames is done: reading it does not stall).
    Frame& f = ring_[current_];
    if (f.pending) read(f);
    f.used = 0;
    f.names.clear();
    f.wall_ms.clear();
}

void PassTimer::close_pass() {
    if (!in_pass_) return;
    glEndQuery(GL_TIME_ELAPSED);
    glFinish();  // the pass's own work done inside its time (see header)
    ring_[current_].wall_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - pass_start_).count());
    in_pass_ = false;
}

void PassTimer::begin(const char* name) {
    if (!in_frame_) return;
    Frame& f = ring_[current_];
    if (in_pass_) close_pass();
    else glFinish();  // the work before it is done before this pass's clock starts
    if (f.used == f.queries.size()) {
        GLuint q = 0;
        glGenQueries(1, &q);
        f.queries.push_back(q);
    }
    f.names.emplace_back(name);
    pass_start_ = std::chrono::steady_clock::now();
    glBeginQuery(GL_TIME_ELAPSED, f.queries[f.used++]);
    in_pass_ = true;
}

void PassTimer::end_frame() {
    if (!in_frame_) return;
    close_pass();
    in_frame_ = false;
    Frame& f = ring_[current_];
    f.pending = f.used > 0;
    f.serial = serial_++;
    current_ = (current_ + 1) % ring_.size();
}

void PassTimer::read(Frame& f) {
    std::vector<PassTime> times;
    for (size_t i = 0; i < f.used; ++i) {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(f.queries[i], GL_QUERY_RESULT, &ns);
        const double gpu = static_cast<double>(ns) * 1e-6, wall = i < f.wall_ms.size() ? f.wall_ms[i] : 0.0;
        // A pass drawn twice in a frame (none today) adds up under its name.
        bool merged = false;
        for (PassTime& t : times)
            if (t.name == f.names[i]) {
                t.ms += wall;
                t.gpu_ms += gpu;
                merged = true;
            }
        if (!merged) times.push_back({f.names[i], wall, gpu});
    }
    f.pending = false;
    if (f.serial > read_serial_) {
        read_serial_ = f.serial;
        last_ = std::move(times);
    }
}

const std::vector<PassTime>& PassTimer::last() {
    // Oldest first, so that last_ ends at the newest frame that is done.
    for (size_t k = 1; k <= ring_.size(); ++k) {
        Frame& f = ring_[(current_ + k - 1) % ring_.size()];
        if (!f.pending) continue;
        GLuint available = 0;
        glGetQueryObjectuiv(f.queries[f.used - 1], GL_QUERY_RESULT_AVAILABLE, &available);
        if (!available) break;  // the later ones are not done either
        read(f);
    }
    return last_;
}

const std::vector<PassTime>& PassTimer::wait_for_last() {
    Frame& f = ring_[(current_ + ring_.size() - 1) % ring_.size()];
    if (f.pending) {
        // The ones before it first, so last_ does not go back to an older frame.
        last();
        if (f.pending) read(f);
    }
    return last_;
}

}  // namespace furlab
