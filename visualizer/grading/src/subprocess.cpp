// Child processes read through a pipe, with an optional time limit (subprocess.h).
#include "shadelab/grading/subprocess.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace shadelab::exercises {

bool SubprocessResult::exited() const {
    return started && WIFEXITED(wait_status);
}

int SubprocessResult::exit_code() const {
    return exited() ? WEXITSTATUS(wait_status) : -1;
}

bool SubprocessResult::signaled() const {
    return started && WIFSIGNALED(wait_status);
}

int SubprocessResult::signal() const {
    return signaled() ? WTERMSIG(wait_status) : 0;
}

int SubprocessResult::shell_status() const {
    if (!started) return 127;
    return exited() ? exit_code() : 128 + signal();
}

namespace {

// Forks; the child's standard output (and error) go into the pipe, and `child` runs there
// (it never returns). The parent reads the pipe until the child closes it or the limit passes.
template <class Child>
SubprocessResult run_child(const Child& child, const SubprocessOptions& options) {
    SubprocessResult result;
    int fds[2];
    if (pipe(fds) != 0) {
        result.error = "pipe: " + std::string(std::strerror(errno));
        return result;
    }
    const bool limited = options.time_limit > 0.0;
    std::fflush(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
        result.error = "fork: " + std::string(std::strerror(errno));
        close(fds[0]);
        close(fds[1]);
        return result;
    }
    if (pid == 0) {
        if (limited) {
            // A group of its own, so that the limit ends whatever it started too, and no
            // life beyond this process's.
            setpgid(0, 0);
            prctl(PR_SET_PDEATHSIG, SIGKILL);
            if (getppid() != parent) _exit(127);
        }
        close(fds[0]);
        dup2(fds[1], STDOUT_FILENO);
        if (options.capture_stderr) dup2(fds[1], STDERR_FILENO);
        close(fds[1]);
        child();
    }
    if (limited) setpgid(pid, pid);  // as the child does: the group exists before any kill
    close(fds[1]);
    result.started = true;
    for (;;) {
        int wait_ms = -1;
        if (limited) {
            const double elapsed =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const double left = options.time_limit - elapsed;
            if (left <= 0) {
                result.timed_out = true;
                if (kill(-pid, SIGKILL) != 0) kill(pid, SIGKILL);
                break;
            }
            wait_ms = int(left * 1000.0) + 1;
        }
        pollfd p{fds[0], POLLIN, 0};
        const int ready = poll(&p, 1, wait_ms);
        if (ready < 0 && errno == EINTR) continue;
        if (ready < 0 && !limited) break;
        if (ready <= 0) continue;
        char buffer[4096];
        const ssize_t n = read(fds[0], buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;  // the child closed its end: it has ended
        std::size_t keep = std::size_t(n);
        if (options.max_output > 0) {
            const std::size_t room = options.max_output - result.output.size();
            if (keep > room) keep = room, result.truncated = true;
        }
        result.output.append(buffer, keep);
    }
    close(fds[0]);
    while (waitpid(pid, &result.wait_status, 0) < 0 && errno == EINTR) {
    }
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace

SubprocessResult run_subprocess(const std::vector<std::string>& args,
                                const SubprocessOptions& options) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    return run_child(
        [&] {
            execvp(argv[0], argv.data());
            std::fprintf(stderr, "cannot run %s\n", args[0].c_str());
            _exit(127);
        },
        options);
}

SubprocessResult run_in_subprocess(const std::function<int()>& body,
                                   const SubprocessOptions& options) {
    return run_child(
        [&] {
            const int code = body();
            std::fflush(nullptr);
            _exit(code);
        },
        options);
}

int run_program(const std::vector<std::string>& args, std::string& output) {
    const SubprocessResult run = run_subprocess(args);
    output += run.output;
    return run.shell_status();
}

}  // namespace shadelab::exercises
