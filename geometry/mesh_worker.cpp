// mesh_worker.cpp: the import worker's parent side (see the header): spawns the worker
// with its standard output on a pipe, reads records while asking the caller's
// progress callback (a false kills the worker), and turns how the worker ended into
// one line. It links no assimp: the worker's side is mesh_worker_main.cpp.
#include "geometry/mesh_worker.hpp"

#include "geometry/mesh_wire.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace furlab {
namespace {

std::string& worker_path() {
    static std::string path;
    return path;
}

std::string gib(size_t bytes) {
    const double g = static_cast<double>(bytes) / double(size_t{1} << 30);
    char buf[32];
    std::snprintf(buf, sizeof buf, g == static_cast<double>(static_cast<long>(g)) ? "%.0f GiB" : "%.1f GiB", g);
    return buf;
}

std::string signal_name(int sig) {
    switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGABRT: return "SIGABRT";
    case SIGILL: return "SIGILL";
    case SIGFPE: return "SIGFPE";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    default: return "signal " + std::to_string(sig);
    }
}

}  // namespace

std::string import_out_of_memory(const std::string& name, size_t limit) {
    return name + ": importing it needs more than " + gib(limit) +
           " of memory, the importer's limit (FURLAB_IMPORT_MEMORY_MB raises it); the file is damaged, hostile or "
           "very large";
}

namespace {

// The worker's environment: ours. Under AddressSanitizer the address-space limit
// cannot be used (its shadow memory reserves terabytes), so its allocator is told
// the same limit instead, and to fail an allocation rather than abort.
std::vector<std::string> worker_environment(const ImportLimits& limits) {
    std::vector<std::string> env;
    bool tunables = false;
    for (char** e = environ; e && *e; ++e) env.emplace_back(*e);
    // glibc's malloc on transparent huge pages: an import touches hundreds of MB that
    // a fresh process must fault in page by page (a 1M-triangle OBJ: 2.1 s -> 1.1-1.6 s).
    for (std::string& v : env)
        if (v.rfind("GLIBC_TUNABLES=", 0) == 0) {
            v += ":glibc.malloc.hugetlb=1";
            tunables = true;
        }
    if (!tunables) env.push_back("GLIBC_TUNABLES=glibc.malloc.hugetlb=1");
#if defined(__SANITIZE_ADDRESS__)
    const std::string mb = std::to_string(limits.max_memory >> 20);
    const std::string add =
        "allocator_may_return_null=1:max_allocation_size_mb=" + mb + ":hard_rss_limit_mb=" + mb;
    bool found = false;
    for (std::string& v : env)
        if (v.rfind("ASAN_OPTIONS=", 0) == 0) {
            v += ":" + add;
            found = true;
        }
    if (!found) env.push_back("ASAN_OPTIONS=" + add);
#else
    (void)limits;
#endif
    return env;
}

// The worker's process, killed and reaped on every way out that has not reaped it.
struct Child {
    pid_t pid = -1;
    int status = 0;
    void kill_now() {
        if (pid > 0) ::kill(pid, SIGKILL);
    }
    bool reap() {
        if (pid <= 0) return true;
        while (::waitpid(pid, &status, 0) < 0)
            if (errno != EINTR) return false;
        pid = -1;
        return true;
    }
    ~Child() {
        kill_now();
        reap();
    }
};

struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

ImportLimits default_import_limits() {
    ImportLimits l;
    if (const char* mb = std::getenv("FURLAB_IMPORT_MEMORY_MB")) {
        char* end = nullptr;
        const unsigned long long v = std::strtoull(mb, &end, 10);
        if (end != mb && *end == '\0' && v >= 64) l.max_memory = static_cast<size_t>(v) << 20;
    }
    return l;
}

void set_import_worker(const std::string& executable) { worker_path() = executable; }
const std::string& import_worker() { return worker_path(); }

std::optional<Mesh> import_mesh(const std::filesystem::path& path, std::string& error, const ImportProgress& progress,
                                ImportDetails* details, const ImportLimits& limits) {
    const std::string name = path.string();
    const std::string& exe = worker_path();
    if (exe.empty()) {
        error = name + ": cannot be imported: this program has no import worker";
        return std::nullopt;
    }
    int pipe_fds[2];
    if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
        error = name + ": cannot start the importer (" + std::strerror(errno) + ")";
        return std::nullopt;
    }
    Fd in{pipe_fds[0]}, out{pipe_fds[1]};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out.fd, STDOUT_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t all, none;
    sigfillset(&all);
    sigemptyset(&none);
    // The editor may block or catch signals; the worker starts with the defaults, so
    // Ctrl+C and a broken pipe end it.
    posix_spawnattr_setsigdefault(&attr, &all);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    std::vector<std::string> args = {exe, "__import-mesh", name, "--max-memory", std::to_string(limits.max_memory),
                                     "--max-cpu", std::to_string(limits.max_cpu_s)};
    std::vector<std::string> env = worker_environment(limits);
    std::vector<char*> argv, envp;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    Child child;
    const int rc = posix_spawn(&child.pid, exe.c_str(), &actions, &attr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) {
        child.pid = -1;
        error = name + ": cannot start the importer " + exe + " (" + std::strerror(rc) + ")";
        return std::nullopt;
    }
    ::close(out.fd);
    out.fd = -1;

    // A bigger pipe: fewer wake-ups while a 100 MB mesh streams through (best effort).
    ::fcntl(in.fd, F_SETPIPE_SZ, 1 << 20);
    const auto started = std::chrono::steady_clock::now();
    auto seconds_since = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
    wire::Reader reader(limits.max_memory);
    std::string worker_error;
    std::vector<std::string> said;
    bool hello = false, killed_by_us = false, cancelled = false, malformed = false;
    float fraction = 0.0f;
    size_t received = 0;
    double worker_s = 0;
    for (;;) {
        if (progress && !progress(fraction)) {
            cancelled = true;
            break;
        }
        if (seconds_since() > limits.timeout_s) {
            killed_by_us = true;
            break;
        }
        pollfd p{in.fd, POLLIN, 0};
        const int ready = ::poll(&p, 1, 100);  // a tenth of a second: how soon a cancel is seen
        if (ready < 0 && errno != EINTR) break;
        if (ready <= 0) continue;
        const wire::Reader::Space space = reader.space();
        const ssize_t n = ::read(in.fd, space.at, space.size);
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (n <= 0) break;  // the worker closed its end: it has ended
        received += static_cast<size_t>(n);
        malformed = !reader.advance(static_cast<size_t>(n));
        for (wire::Reader::Message& r : reader.messages) {
            if (!hello) {
                if (r.type != wire::Record::hello || !wire::is_hello(r.payload)) {
                    malformed = true;
                    break;
                }
                hello = true;
            } else if (r.type == wire::Record::progress) {
                if (auto f = wire::read_progress(r.payload)) fraction = std::max(fraction, *f);
            } else if (r.type == wire::Record::warning) {
                said.push_back(std::move(r.payload));
            } else if (r.type == wire::Record::error) {
                worker_error = std::move(r.payload);
            } else if (r.type == wire::Record::timing) {
                worker_s = wire::read_timing(r.payload).value_or(0.0);
            }
        }
        reader.messages.clear();
        if (malformed || (!hello && reader.mesh)) break;
    }
    if (cancelled || killed_by_us || malformed) child.kill_now();
    child.reap();
    if (details) {
        details->total_s = seconds_since();
        details->worker_s = worker_s;
        details->received_bytes = received;
    }
    if (cancelled) {
        error = name + ": cancelled";
        return std::nullopt;
    }
    if (malformed || (!hello && reader.mesh)) {
        error = name + ": the importer " + exe + " answered wrongly (" +
                (reader.error().empty() ? std::string("no greeting") : reader.error()) + ")";
        return std::nullopt;
    }
    if (killed_by_us) {
        error = name + ": the importer took longer than " + std::to_string(static_cast<int>(limits.timeout_s)) +
                " s and was stopped; the file is damaged, hostile or very large";
        return std::nullopt;
    }
    const int st = child.status;
    if (WIFEXITED(st) && WEXITSTATUS(st) == 0 && reader.mesh) {
        if (details) details->warnings.insert(details->warnings.end(), said.begin(), said.end());
        return std::move(reader.mesh);
    }
    if (!worker_error.empty()) error = worker_error;
    else if (WIFSIGNALED(st) && WTERMSIG(st) == SIGXCPU)
        error = name + ": the importer used more than " + std::to_string(limits.max_cpu_s) +
                " s of CPU and was stopped; the file is damaged, hostile or very large";
    else if (WIFSIGNALED(st))
        error = name + ": the importer crashed (" + signal_name(WTERMSIG(st)) + "); the file is damaged or hostile";
    else if (WIFEXITED(st) && WEXITSTATUS(st) == 3)
        error = import_out_of_memory(name, limits.max_memory);
    else if (!hello)
        error = name + ": the importer " + exe + " did not start as one (exit status " +
                std::to_string(WIFEXITED(st) ? WEXITSTATUS(st) : -1) + ")";
    else
        error = name + ": the importer stopped without an answer (exit status " +
                std::to_string(WIFEXITED(st) ? WEXITSTATUS(st) : -1) + "); the file is damaged or hostile";
    return std::nullopt;
}

}  // namespace furlab
