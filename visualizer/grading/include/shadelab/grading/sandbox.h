// The sandbox a student's code runs in: the grader's checks, the child that loads the module,
// and the student's build. Limits on CPU time, memory, processes and file size, and, where the
// kernel allows it, namespaces of its own: a PID namespace (nothing outside can be named, so
// nothing outside can be signalled, and everything in it ends with it), a network namespace
// without interfaces, and a private mount namespace where every file system is read-only but a
// scratch directory (on /tmp). As root the code runs as the unprivileged user nobody; without
// root, unprivileged user namespaces give the same namespaces when the kernel permits them,
// and where it does not, the limits alone apply and the notes say so.
#pragma once

#include <cstddef>
#include <string>

namespace shadelab::exercises {

struct SandboxLimits {
    bool enabled = false;        // false: nothing of the rest applies
    double cpu_seconds = 0.0;    // RLIMIT_CPU, soft = hard (the kernel's SIGKILL); 0: none
    std::size_t memory = 0;      // RLIMIT_AS in bytes; 0: none (never under AddressSanitizer)
    std::size_t file_size = 0;   // RLIMIT_FSIZE in bytes; 0: none
    bool no_processes = false;   // RLIMIT_NPROC 0: no fork, no thread, no daemon
    bool namespaces = false;     // its own PID and network namespaces
    bool private_files = false;  // with namespaces: read-only files, `scratch` on /tmp
    bool drop_user = false;      // as root: run as nobody
    std::string scratch;         // the writable directory (private_files), made by the caller
    // What the checks read (the project's folder): as root, the code stays root, and says so,
    // when nobody could not read it (a checkout in a folder only root may enter).
    std::string read_dir;
};

// What the sandbox entered gave: notes for the feedback, and where the scratch directory is
// inside it (/tmp when bound there, else `scratch` itself).
struct SandboxEntered {
    std::string notes;
    std::string scratch;
};

// In a forked child, before anything of the student's runs. A PID namespace needs a new
// process as its first: the calling process forks once more, waits for that one and ends as
// it ends (the same exit status or signal), so only the sandboxed process returns from here;
// the waiting process closes every descriptor first, holding none of the caller's pipes.
SandboxEntered enter_sandbox(const SandboxLimits& limits);

// The user a root grader gives a student's code (nobody), for the scratch directory's owner.
unsigned sandbox_uid();

// Whether this process was built with AddressSanitizer (which needs all address space).
bool address_sanitizer();

}  // namespace shadelab::exercises
