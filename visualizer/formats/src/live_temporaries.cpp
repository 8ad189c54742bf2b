// The table of temporary files being written, its signal handler, and the removal of the
// temporaries of writers that ended without removing theirs (live_temporaries.h).
#include "live_temporaries.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <string_view>

#include <dirent.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace shadelab::formats::detail {

namespace {

// One entry of the table. `state` says whether `path` may be read: a handler reads only live
// entries, and a writer changes an entry's path only while it holds it in Filling.
enum State : int { kFree = 0, kFilling = 1, kLive = 2 };
constexpr std::size_t kPathBytes = 4096;  // PATH_MAX on Linux, its terminating NUL included
struct Entry {
    std::atomic<int> state{kFree};
    pid_t pid = 0;  // the process that made it (a forked child has a copy of the table)
    char path[kPathBytes] = {};
};
static_assert(std::atomic<int>::is_always_lock_free, "read by a signal handler");
constexpr std::size_t kEntries = 64;  // writers at once; more are left to the next writer
std::array<Entry, kEntries> g_entries;

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_live_temporaries(int sig) {
    const pid_t self = ::getpid();
    for (Entry& e : g_entries)
        if (e.state.load(std::memory_order_acquire) == kLive && e.pid == self) ::unlink(e.path);
    // The signal's default action, as if this handler had not been there: the process ends by
    // it (the shell sees "killed by SIGINT"), once this handler returns and unblocks it.
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    ::sigaction(sig, &dfl, nullptr);
    ::raise(sig);
}

// Installs the handler where the program left the default action; checked at every use, as a
// program may set or reset its handlers at any time (a test harness does).
void install_handlers() {
    for (const int sig : kSignals) {
        struct sigaction now {};
        if (::sigaction(sig, nullptr, &now) != 0) continue;
        if ((now.sa_flags & SA_SIGINFO) != 0 || now.sa_handler != SIG_DFL) continue;
        struct sigaction act {};
        act.sa_handler = remove_live_temporaries;
        sigemptyset(&act.sa_mask);
        for (const int other : kSignals) sigaddset(&act.sa_mask, other);
        act.sa_flags = SA_RESTART;
        ::sigaction(sig, &act, nullptr);
    }
}

bool all_digits(std::string_view s) {
    if (s.empty()) return false;
    for (const char c : s)
        if (c < '0' || c > '9') return false;
    return true;
}

}  // namespace

LiveTemporary::LiveTemporary(const std::filesystem::path& temp) {
    install_handlers();
    const std::string& name = temp.native();
    if (name.size() >= kPathBytes) return;
    for (std::size_t i = 0; i < kEntries; ++i) {
        int expected = kFree;
        if (!g_entries[i].state.compare_exchange_strong(expected, kFilling,
                                                        std::memory_order_acq_rel))
            continue;
        std::memcpy(g_entries[i].path, name.c_str(), name.size() + 1);
        g_entries[i].pid = ::getpid();
        g_entries[i].state.store(kLive, std::memory_order_release);
        slot_ = int(i);
        return;
    }
}

LiveTemporary::~LiveTemporary() {
    if (slot_ >= 0) g_entries[std::size_t(slot_)].state.store(kFree, std::memory_order_release);
}

void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& name) {
    const std::filesystem::path where = dir.empty() ? std::filesystem::path(".") : dir;
    DIR* d = ::opendir(where.c_str());
    if (d == nullptr) return;
    const pid_t self = ::getpid();
    constexpr std::size_t kNameMax = 255;
    while (const dirent* e = ::readdir(d)) {
        const std::string_view entry = e->d_name;
        // ".NAME.tmp-PID-N": NAME the output's name, or its start when the whole would pass
        // kNameMax (the temporary name is then exactly kNameMax bytes).
        if (entry.size() < 2 || entry[0] != '.') continue;
        const std::size_t tmp = entry.rfind(".tmp-");
        if (tmp == std::string_view::npos || tmp < 1) continue;
        const std::string_view of = entry.substr(1, tmp - 1);
        const std::string_view numbers = entry.substr(tmp + 5);
        const std::size_t dash = numbers.find('-');
        if (dash == std::string_view::npos || !all_digits(numbers.substr(0, dash)) ||
            !all_digits(numbers.substr(dash + 1)) || dash > 9)
            continue;
        const bool same_name = of == name || (entry.size() == kNameMax && of.size() < name.size() &&
                                              std::string_view(name).substr(0, of.size()) == of);
        if (!same_name) continue;
        pid_t pid = 0;
        for (const char c : numbers.substr(0, dash)) pid = pid * 10 + (c - '0');
        if (pid <= 0 || pid == self) continue;
        // Only a process that is surely gone: EPERM is a running process of another user.
        if (::kill(pid, 0) == 0 || errno != ESRCH) continue;
        const std::filesystem::path stale = where / std::string(entry);
        struct stat st {};
        if (::lstat(stale.c_str(), &st) == 0 && S_ISREG(st.st_mode)) ::unlink(stale.c_str());
    }
    ::closedir(d);
}

}  // namespace shadelab::formats::detail
