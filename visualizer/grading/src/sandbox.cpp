// The sandbox of a student's code: limits, namespaces, files, user (sandbox.h).
#include "shadelab/grading/sandbox.h"

#include <fcntl.h>
#include <grp.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace shadelab::exercises {

namespace {

// Whether a user of no group could read `dir`: every folder on its path may be entered by
// others, and it may be read by them. An empty path needs nothing.
bool others_may_read(const std::string& dir) {
    if (dir.empty()) return true;
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0 || !(st.st_mode & S_IROTH) || !(st.st_mode & S_IXOTH))
        return false;
    for (std::string p = dir; p.size() > 1;) {
        const std::size_t slash = p.find_last_of('/');
        p = slash == 0 ? "/" : p.substr(0, slash);
        if (p.empty() || ::stat(p.c_str(), &st) != 0 || !(st.st_mode & S_IXOTH)) return false;
    }
    return true;
}

constexpr unsigned kNobody = 65534;

void limit(int resource, rlim_t value) {
    const rlimit r{value, value};
    setrlimit(resource, &r);
}

bool write_file(const char* path, const std::string& text) {
    const int fd = open(path, O_WRONLY | O_CLOEXEC);
    if (fd < 0) return false;
    const bool ok = write(fd, text.data(), text.size()) == ssize_t(text.size());
    close(fd);
    return ok;
}

// The waiting process of a PID namespace: ends as the namespace's first process ends.
[[noreturn]] void wait_and_mirror(pid_t child) {
    for (int fd = 0; fd < 1024; ++fd) close(fd);
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFSIGNALED(status)) {
        limit(RLIMIT_CORE, 0);
        signal(WTERMSIG(status), SIG_DFL);
        kill(getpid(), WTERMSIG(status));
        _exit(128 + WTERMSIG(status));
    }
    _exit(WIFEXITED(status) ? WEXITSTATUS(status) : 127);
}

// Every mount read-only but /tmp (the scratch directory), /dev/shm and /proc: as many as
// could be remounted, of how many.
std::pair<int, int> remount_read_only() {
    std::ifstream mounts("/proc/self/mounts");
    std::vector<std::string> points;
    for (std::string line; std::getline(mounts, line);) {
        std::istringstream fields(line);
        std::string device, point;
        fields >> device >> point;
        if (point.find('\\') != std::string::npos) continue;  // an escaped name: leave it
        if (point == "/tmp" || point == "/dev/shm" || point.rfind("/proc", 0) == 0) continue;
        points.push_back(point);
    }
    int done = 0;
    for (const std::string& point : points) {
        struct statvfs st {};
        unsigned long flags = MS_REMOUNT | MS_BIND | MS_RDONLY;
        if (statvfs(point.c_str(), &st) == 0) {  // the locked flags must be kept
            if (st.f_flag & ST_NOSUID) flags |= MS_NOSUID;
            if (st.f_flag & ST_NODEV) flags |= MS_NODEV;
            if (st.f_flag & ST_NOEXEC) flags |= MS_NOEXEC;
            if (st.f_flag & ST_NOATIME) flags |= MS_NOATIME;
            if (st.f_flag & ST_NODIRATIME) flags |= MS_NODIRATIME;
            if (st.f_flag & ST_RELATIME) flags |= MS_RELATIME;
        }
        if (mount(nullptr, point.c_str(), nullptr, flags, nullptr) == 0) ++done;
    }
    return {done, int(points.size())};
}

}  // namespace

unsigned sandbox_uid() {
    return kNobody;
}

bool address_sanitizer() {
#if defined(__SANITIZE_ADDRESS__)
    return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    return true;
#else
    return false;
#endif
#else
    return false;
#endif
}

SandboxEntered enter_sandbox(const SandboxLimits& s) {
    SandboxEntered entered;
    entered.scratch = s.scratch;
    if (!s.enabled) return entered;
    std::vector<std::string> notes;
    const bool root = geteuid() == 0;
    const uid_t uid = getuid();
    const gid_t gid = getgid();
    bool in_namespaces = false;
    if (s.namespaces) {
        const int own = CLONE_NEWPID | CLONE_NEWNET | (s.private_files ? CLONE_NEWNS : 0);
        in_namespaces = unshare(own | (root ? 0 : CLONE_NEWUSER)) == 0;
        if (!in_namespaces)
            notes.push_back(std::string("no namespaces of its own (") + std::strerror(errno) +
                            "): the network is reachable and other processes can be named");
    }
    if (in_namespaces) {
        const pid_t first = fork();
        if (first < 0) _exit(127);
        if (first > 0) wait_and_mirror(first);
        prctl(PR_SET_PDEATHSIG, SIGKILL);  // the waiting process killed: this one too
        if (!root) {                       // map the user onto itself, so that files are made as it
            prctl(PR_SET_DUMPABLE, 1);
            write_file("/proc/self/setgroups", "deny");
            write_file("/proc/self/uid_map",
                       std::to_string(uid) + " " + std::to_string(uid) + " 1");
            write_file("/proc/self/gid_map",
                       std::to_string(gid) + " " + std::to_string(gid) + " 1");
            prctl(PR_SET_DUMPABLE, 0);
        }
        notes.push_back("its own PID and network namespaces");
        if (s.private_files) {
            mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr);
            bool scratch = false;
            if (!s.scratch.empty() &&
                mount(s.scratch.c_str(), "/tmp", nullptr, MS_BIND | MS_REC, nullptr) == 0) {
                scratch = true;
                entered.scratch = "/tmp";
            }
            mount("tmpfs", "/dev/shm", "tmpfs", MS_NOSUID | MS_NODEV, "size=16m");
            mount("proc", "/proc", "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC, nullptr);
            const auto [done, of] = remount_read_only();
            notes.push_back((done == of ? std::string("files read-only")
                                        : "files read-only but " + std::to_string(of - done) +
                                              " of " + std::to_string(of) + " mounts") +
                            (scratch ? ", a scratch directory on /tmp" : ""));
        }
    }
    if (s.drop_user && root && !others_may_read(s.read_dir)) {
        notes.push_back("still root (" + s.read_dir + " is not readable by the user nobody)");
    } else if (s.drop_user && root) {
        const gid_t none[1] = {kNobody};
        if (setgroups(1, none) == 0 && setgid(kNobody) == 0 && setuid(kNobody) == 0)
            notes.push_back("the user nobody");
        else
            notes.push_back(std::string("still root (") + std::strerror(errno) + ")");
    } else if (s.drop_user) {
        notes.push_back(in_namespaces && s.private_files
                            ? "your own user (not root)"
                            : "your own user (not root: the files you may write, it may write)");
    }
    prctl(PR_SET_NO_NEW_PRIVS, 1);
    limit(RLIMIT_CORE, 0);
    if (s.cpu_seconds > 0) limit(RLIMIT_CPU, rlim_t(std::ceil(s.cpu_seconds)));
    if (s.memory > 0 && !address_sanitizer()) limit(RLIMIT_AS, rlim_t(s.memory));
    if (s.file_size > 0) limit(RLIMIT_FSIZE, rlim_t(s.file_size));
    if (s.no_processes) limit(RLIMIT_NPROC, 0);
    std::string limits = "limits: CPU " + std::to_string(int(std::ceil(s.cpu_seconds))) + " s";
    if (s.memory > 0)
        limits += address_sanitizer() ? ", memory unlimited (AddressSanitizer)"
                                      : ", memory " + std::to_string(s.memory >> 20) + " MiB";
    if (s.file_size > 0) limits += ", files " + std::to_string(s.file_size >> 20) + " MiB";
    if (s.no_processes) limits += ", no new processes";
    notes.push_back(limits);
    for (std::size_t i = 0; i < notes.size(); ++i) entered.notes += (i ? "; " : "") + notes[i];
    return entered;
}

}  // namespace shadelab::exercises
