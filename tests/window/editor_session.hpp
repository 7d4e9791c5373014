// editor_session.hpp: running the real editor in a fresh Xvfb display for the window
// tests: run_under_xvfb, the bash helpers that drive it with xdotool while waiting
// for its --test-events lines (never for a fixed time), and editor_session, a whole
// scripted session in a test's folder. Shared by the window test files; not a test
// itself.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <sys/wait.h>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace furlab::test {

namespace fs = std::filesystem;

inline int run(const std::string& cmd) {
    int s = std::system(cmd.c_str());
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

// Runs `command` (the editor, or a shell script that drives it) in a fresh Xvfb
// display, with `config` as XDG_CONFIG_HOME and its output in `log`; the exit status.
// Leak checking is off for the editor process only: glfwTerminate unloads Mesa's GLX
// driver, after which LeakSanitizer reports two 56-byte blocks of the driver's with no
// stack to name or suppress them by. Address and UB checks stay on.
// The X authority file is ours (-f), in a folder of its own that we remove ignoring
// errors: left to itself xvfb-run makes a temporary folder and exits 5 when removing
// it fails after the command ended, which once failed a passing test in CI.
inline int run_under_xvfb(const fs::path& config, const std::string& command, const fs::path& log) {
    static int count = 0;
    const fs::path auth = fs::temp_directory_path() /
                          ("furlab-xauth-" + std::to_string(::getpid()) + "-" + std::to_string(++count));
    std::error_code ec;
    fs::create_directories(auth, ec);
    const int status = run("ASAN_OPTIONS=detect_leaks=0 XDG_CONFIG_HOME=" + config.string() + " xvfb-run -a -f " +
                           (auth / "Xauthority").string() + " -s '-screen 0 1280x800x24' " + command + " > " +
                           log.string() + " 2>&1");
    fs::remove_all(auth, ec);
    return status;
}

inline float luma(const uint8_t* p) { return 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]; }

// The start of a bash script that drives the editor: functions that wait for the
// editor's "furlab-event: ..." lines (--test-events) in `log`, where its stderr goes,
// instead of sleeping and hoping it is ready. Their bound (120 s) is for a failure,
// not a pace: under load they wait as long as the editor needs. $P is the editor.
// Script lines that fold the preset list (open at start, it pushes the coats and the
// settings below a 1280x800 window) and wait until the coats' controls have moved.
inline std::string fold_presets_script() {
    return R"sh(N=$(grep -c 'furlab-event: coat widgets told' "$LOG")
xdotool mousemove $(grep -m1 'furlab-event: group presets at' "$LOG" | sed 's/.* at //') click 1
wait_count 'furlab-event: coat widgets told' $((N + 1)) || exit 1
)sh";
}

inline std::string script_helpers(const fs::path& log) {
    return "set -u\nLOG=\"" + log.string() + R"sh("
# wait_for TEXT: until the log has TEXT; fails when the editor ends without it.
wait_for() {
  for i in $(seq 1 600); do
    grep -qF -- "$1" "$LOG" && return 0
    kill -0 $P 2> /dev/null || { grep -qF -- "$1" "$LOG" && return 0; echo "the editor ended before: $1"; return 1; }
    sleep 0.2
  done
  echo "timed out waiting for: $1"; return 1
}
# wait_count TEXT N: until the log has TEXT on N lines.
wait_count() {
  for i in $(seq 1 600); do
    [ "$(grep -cF -- "$1" "$LOG")" -ge "$2" ] && return 0
    kill -0 $P 2> /dev/null || { echo "the editor ended before $2 times: $1"; return 1; }
    sleep 0.2
  done
  echo "timed out waiting for $2 times: $1"; return 1
}
last_frame() { grep -o 'furlab-event: frame [0-9]* drawn at [0-9.]*' "$LOG" | tail -n 1; }
# wait_frames N: until N more frames have been drawn.
wait_frames() {
  local n; n=$(last_frame | awk '{print $3}')
  wait_for "furlab-event: frame $(( ${n:-0} + $1 )) drawn"
}
# wait_editor_seconds S: until the editor draws a frame S s (its own clock) after the
# last one, so that whatever its frames would do in S s (a watch poll) has been done.
wait_editor_seconds() {
  local goal; goal=$(last_frame | awk -v s="$1" '{print $NF + s}')
  for i in $(seq 1 600); do
    last_frame | awk -v g="$goal" '{exit !($NF >= g)}' && return 0
    kill -0 $P 2> /dev/null || { echo "the editor ended within $1 s"; return 1; }
    sleep 0.2
  done
  echo "timed out waiting for $1 s of the editor's frames"; return 1
}
)sh";
}

// A bash script for run_under_xvfb: starts the editor with `args`, waits until it is
// ready for input, runs `actions` (xdotool lines, which may use the helpers above),
// presses Ctrl+Q, which must end the editor within 60 s, and exits with the editor's
// status. The editor's stderr is appended to the script's output at the end.
inline std::string session_script(const fs::path& log, const std::string& args, const std::string& actions) {
    return script_helpers(log) + "trap 'cat \"$LOG\"' EXIT\n\"" + FURLAB_TEST_BINARY + "\" --test-events " + args +
           R"( 2> "$LOG" &
P=$!
wait_for 'furlab-event: ready' || exit 1
)" + actions + R"(xdotool key ctrl+q
for i in $(seq 1 120); do kill -0 $P 2> /dev/null || break; sleep 0.5; done
kill -0 $P 2> /dev/null && { echo "still running 60 s after Ctrl+Q"; kill $P; exit 1; }
wait $P
)";
}

// One session_script run in `dir`: its working directory (and $DIR in the script),
// with `config` (dir when empty) as the config folder and dir/data as XDG_DATA_HOME
// (where the artist's presets go). The script is dir/NAME.sh, the editor's log
// dir/NAME.log and the script's output dir/NAME.out; returns the exit status.
inline int editor_session(const fs::path& dir, const std::string& name, const std::string& args,
                          const std::string& actions, const fs::path& config = {}) {
    const fs::path log = dir / (name + ".log"), script = dir / (name + ".sh");
    std::ofstream(script) << "cd \"" << dir.string() << "\"\nexport XDG_DATA_HOME=\"" << (dir / "data").string()
                          << "\"\nDIR=\"" << dir.string() << "\"\n"
                          << session_script(log, args, actions);
    return run_under_xvfb(config.empty() ? dir : config, "bash " + script.string(), dir / (name + ".out"));
}

// The screenshots (F12, Shift+F12) a session's log says it saved, in order.
inline std::vector<std::string> screenshots(const std::string& log) {
    std::vector<std::string> shots;
    const std::regex saved(R"(furlab-event: saved (furlab-\d{8}-\d{6}(?:-\d+)?\.png))");
    for (std::sregex_iterator it(log.begin(), log.end(), saved), end; it != end; ++it) shots.push_back((*it)[1]);
    return shots;
}

}  // namespace furlab::test
