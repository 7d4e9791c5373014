// pass_timer.hpp: what each pass of a frame costs (the base surface, the shells or
// the march, the fins, the post filter), two ways:
// - `ms`: the wall time from the pass's start to its end with the work before it and
//   its own finished (glFinish at each boundary), so it holds everything the pass
//   costs: the driver, the vertex and binning work, the shading;
// - `gpu_ms`: a GL timer query around it (GL_TIME_ELAPSED, core in GL 3.3), what a
//   GPU's own clock says. On llvmpipe this sees only a sliver: 0.18 ms for a base pass
//   whose `ms` is tens of ms (its rasteriser takes the query's timestamps when a binned
//   scene runs, not when the work is issued), so read `ms` there.
// The queries' results are read when they are ready (a ring of three frames, never a
// stall): last() is the newest frame that has finished; wait_for_last() waits for the
// frame just drawn (the bench). Passes do not nest: begin() ends the pass before it.
// A timed frame is slower than an untimed one (its passes no longer overlap): take
// the fps from untimed frames. Off, it issues no GL call at all. Not here: which
// passes a frame has (the Renderer names them), or showing the times.
#pragma once

#include <epoxy/gl.h>

#include <array>
#include <chrono>
#include <string>
#include <vector>

namespace furlab {

struct PassTime {
    std::string name;
    double ms = 0;      // wall time, the pass finished (see above)
    double gpu_ms = 0;  // its GL timer query
};

class PassTimer {
public:
    PassTimer() = default;
    PassTimer(const PassTimer&) = delete;
    PassTimer& operator=(const PassTimer&) = delete;
    ~PassTimer();

    void set_enabled(bool on) { enabled_ = on; }
    bool enabled() const { return enabled_; }

    void begin_frame();
    void begin(const char* name);  // ends the pass before it, if one is open
    void end_frame();              // ends the open pass; the frame's queries wait in the ring

    // The newest frame whose times are all in (never waits); empty until one is.
    const std::vector<PassTime>& last();
    // Waits for the frame just ended and returns its times (for the bench, after glFinish).
    const std::vector<PassTime>& wait_for_last();

private:
    struct Frame {
        std::vector<GLuint> queries;
        std::vector<std::string> names;
        std::vector<double> wall_ms;
        size_t used = 0;
        bool pending = false;
        long long serial = 0;
    };
    void read(Frame& f);

    bool enabled_ = false;
    bool in_frame_ = false, in_pass_ = false;
    std::chrono::steady_clock::time_point pass_start_;
    void close_pass();
    std::array<Frame, 3> ring_;
    size_t current_ = 0;
    long long serial_ = 0, read_serial_ = -1;
    std::vector<PassTime> last_;
};

}  // namespace furlab
