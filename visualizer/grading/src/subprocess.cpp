// Child processes read through a pipe, with an optional time limit (subprocess.h).
#include "shadelab/grading/subprocess.h"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/random.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>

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

double since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Random bytes as hex (getrandom; a clock-seeded fallback should it fail).
std::string random_hex(std::size_t bytes) {
    std::vector<unsigned char> b(bytes);
    if (getrandom(b.data(), b.size(), 0) != ssize_t(b.size())) {
        unsigned long long x = static_cast<unsigned long long>(
            std::chrono::steady_clock::now().time_since_epoch().count());
        for (unsigned char& c : b)
            c = static_cast<unsigned char>((x = x * 6364136223846793005ull + 1) >> 56);
    }
    static const char digits[] = "0123456789abcdef";
    std::string s;
    for (unsigned char c : b) s += digits[c >> 4], s += digits[c & 15];
    return s;
}

// The processes whose parent is this one.
std::set<pid_t> children_now() {
    std::set<pid_t> found;
    const std::string self = std::to_string(getpid());
    DIR* proc = opendir("/proc");
    if (!proc) return found;
    while (dirent* e = readdir(proc)) {
        if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
        std::FILE* f = std::fopen(("/proc/" + std::string(e->d_name) + "/stat").c_str(), "r");
        if (!f) continue;
        char text[512] = {};
        const std::size_t n = std::fread(text, 1, sizeof text - 1, f);
        std::fclose(f);
        const char* paren = std::strrchr(text, ')');
        if (!paren || std::size_t(paren - text) + 4 > n) continue;
        int ppid = 0;
        char state = 0;
        if (std::sscanf(paren + 2, "%c %d", &state, &ppid) == 2 && std::to_string(ppid) == self)
            found.insert(pid_t(std::atoi(e->d_name)));
    }
    closedir(proc);
    return found;
}

// Ends every process this one adopted since `before` (a child's children left behind, which
// PR_SET_CHILD_SUBREAPER hands here), until none is left.
void end_adopted(const std::set<pid_t>& before) {
    for (int round = 0; round < 1000; ++round) {
        bool any = false;
        for (pid_t pid : children_now()) {
            if (before.count(pid)) continue;
            any = true;
            kill(pid, SIGKILL);
            while (waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
            }
        }
        if (!any) return;
    }
}

void close_from(int first, int last) {
#ifdef SYS_close_range
    if (syscall(SYS_close_range, unsigned(first), unsigned(last), 0u) == 0) return;
#endif
    for (int fd = first; fd <= std::min(last, 4095); ++fd) close(fd);
}

struct Stream {
    int fd = -1;
    std::string* text = nullptr;
    std::size_t max = 0;
    bool* truncated = nullptr;
    bool open() const { return fd >= 0; }
};

// Reads what is there (non-blocking); false at the end of the stream.
bool read_some(Stream& s) {
    char buffer[16384];
    for (int i = 0; i < 16; ++i) {
        const ssize_t n = read(s.fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno == EAGAIN;
        if (n == 0) return false;
        std::size_t keep = std::size_t(n);
        if (s.max > 0) {
            const std::size_t room = s.max - std::min(s.max, s.text->size());
            if (keep > room) keep = room, *s.truncated = true;
        }
        s.text->append(buffer, keep);
        // Past the bound the stream is closed: a writer that goes on gets EPIPE (SIGPIPE), and
        // one in a group of its own is ended (run_child), as one that ignores SIGPIPE would
        // write on until its time limit.
        if (keep < std::size_t(n)) return false;
    }
    return true;
}

// Forks; the child's standard output (and error) go into a pipe, its verdict (when asked)
// into another, and `child` runs there (it never returns). The parent reads both until the
// child has ended (or both are closed) or the limit passes.
template <class Child>
SubprocessResult run_child(const Child& child, const SubprocessOptions& options,
                           bool with_verdict) {
    SubprocessResult result;
    int out[2] = {-1, -1}, verdict[2] = {-1, -1};
    if (pipe2(out, O_CLOEXEC) != 0 || (with_verdict && pipe2(verdict, O_CLOEXEC) != 0)) {
        result.error = "pipe: " + std::string(std::strerror(errno));
        for (int fd : {out[0], out[1], verdict[0], verdict[1]})
            if (fd >= 0) close(fd);
        return result;
    }
    const bool limited = options.time_limit > 0.0;
    static const bool subreaper = prctl(PR_SET_CHILD_SUBREAPER, 1) == 0;
    (void)subreaper;
    const std::set<pid_t> before = limited ? children_now() : std::set<pid_t>{};
    VerdictChannel channel;
    if (with_verdict) {
        channel.token = random_hex(16);
        channel.fd = 200 + int(std::stoul(random_hex(2), nullptr, 16) % 800);
    }
    std::fflush(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
        result.error = "fork: " + std::string(std::strerror(errno));
        for (int fd : {out[0], out[1], verdict[0], verdict[1]})
            if (fd >= 0) close(fd);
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
        const int null = open("/dev/null", O_RDONLY);
        if (null >= 0) dup2(null, STDIN_FILENO);
        dup2(out[1], STDOUT_FILENO);
        if (options.capture_stderr) dup2(out[1], STDERR_FILENO);
        if (with_verdict) {
            dup2(verdict[1], channel.fd);
            close_from(3, channel.fd - 1);
            close_from(channel.fd + 1, 1 << 20);
        } else {
            close_from(3, 1 << 20);
        }
        channel.sandbox = enter_sandbox(options.sandbox);
        child(channel);
    }
    if (limited) setpgid(pid, pid);  // as the child does: the group exists before any kill
    close(out[1]);
    if (with_verdict) close(verdict[1]);
    result.started = true;
    int pidfd = -1;
#ifdef SYS_pidfd_open
    pidfd = int(syscall(SYS_pidfd_open, pid, 0));
#endif
    Stream streams[2] = {{out[0], &result.output, options.max_output, &result.truncated},
                         {verdict[0], &result.verdict, options.max_verdict, &result.truncated}};
    for (Stream& s : streams)
        if (s.open()) fcntl(s.fd, F_SETFL, O_NONBLOCK);
    bool ended = false;
    while (!ended && (streams[0].open() || streams[1].open())) {
        int wait_ms = -1;
        if (limited) {
            const double left = options.time_limit - since(start);
            if (left <= 0) {
                result.timed_out = true;
                if (kill(-pid, SIGKILL) != 0) kill(pid, SIGKILL);
                break;
            }
            wait_ms = int(left * 1000.0) + 1;
        }
        pollfd p[3] = {{streams[0].fd, POLLIN, 0}, {streams[1].fd, POLLIN, 0}, {pidfd, POLLIN, 0}};
        const int ready = poll(p, 3, wait_ms);
        if (ready < 0 && errno == EINTR) continue;
        if (ready < 0) break;
        if (p[2].revents) ended = true;  // the child has ended: what is left is read below
        for (int k = 0; k < 2; ++k)
            if (p[k].revents && !read_some(streams[k])) close(streams[k].fd), streams[k].fd = -1;
        if (limited && result.truncated && !ended) {
            // Past the output bound: nothing more of it is read, so the child is ended now.
            result.cut_off = true;
            if (kill(-pid, SIGKILL) != 0) kill(pid, SIGKILL);
            break;
        }
    }
    // The rest of what an ended child wrote (a process it left may hold the pipes: they are
    // read as far as they hold data now, not to their end).
    for (Stream& s : streams)
        if (s.open()) read_some(s), close(s.fd), s.fd = -1;
    if (pidfd >= 0) close(pidfd);
    while (waitpid(pid, &result.wait_status, 0) < 0 && errno == EINTR) {
    }
    if (limited) {
        kill(-pid, SIGKILL);  // whatever is left of the child's group
        end_adopted(before);  // and whatever left it
    }
    result.seconds = since(start);
    if (with_verdict) {
        const std::string head = channel.token + "\n";
        result.verdict_given = result.verdict.compare(0, head.size(), head) == 0;
        result.verdict_forged = !result.verdict_given && !result.verdict.empty();
        result.verdict = result.verdict_given ? result.verdict.substr(head.size()) : "";
    }
    return result;
}

}  // namespace

void write_verdict(const VerdictChannel& channel, const std::string& text) {
    const std::string all = channel.token + "\n" + text;
    std::size_t done = 0;
    while (done < all.size()) {
        const ssize_t n = write(channel.fd, all.data() + done, all.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        done += std::size_t(n);
    }
}

SubprocessResult run_subprocess(const std::vector<std::string>& args,
                                const SubprocessOptions& options) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    return run_child(
        [&](const VerdictChannel&) {
            execvp(argv[0], argv.data());
            std::fprintf(stderr, "cannot run %s\n", args[0].c_str());
            _exit(127);
        },
        options, false);
}

SubprocessResult run_in_subprocess(const std::function<int()>& body,
                                   const SubprocessOptions& options) {
    return run_child(
        [&](const VerdictChannel&) {
            const int code = body();
            std::fflush(nullptr);
            _exit(code);
        },
        options, false);
}

SubprocessResult run_with_verdict(const std::function<int(const VerdictChannel&)>& body,
                                  const SubprocessOptions& options) {
    return run_child(
        [&](const VerdictChannel& channel) {
            const int code = body(channel);
            std::fflush(nullptr);
            _exit(code);
        },
        options, true);
}

int run_program(const std::vector<std::string>& args, std::string& output) {
    const SubprocessResult run = run_subprocess(args);
    output += run.output;
    return run.shell_status();
}

}  // namespace shadelab::exercises
