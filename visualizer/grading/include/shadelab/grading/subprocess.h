// A child process whose output is read through a pipe: a program run with its arguments (no
// shell), or a function of this program run in a fork. The one way the grading module runs
// anything: the student's build (cmake), the grader run by the command line, and each check
// the grader runs in a process of its own with a time limit, in a sandbox (sandbox.h), its
// verdict on a channel of its own that the student's code is not told of.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "shadelab/grading/sandbox.h"

namespace shadelab::exercises {

// Where a check writes its verdict: a pipe at a descriptor number drawn at random, and a
// random token that must begin what is written. The student's code, in the same process, is
// told neither; whatever ends the process without the grader's own write (exit(0), _exit(0),
// a signal) leaves no verdict.
struct VerdictChannel {
    int fd = -1;
    std::string token;
    SandboxEntered sandbox;  // what the sandbox gave (notes, where the scratch directory is)
};
// Writes the token, a newline and `text` to the channel (once, at the end of a check).
void write_verdict(const VerdictChannel& channel, const std::string& text);

struct SubprocessOptions {
    // Seconds the child may run; 0: no limit. With a limit the child runs in a process group
    // of its own, which is killed as a whole (SIGKILL) when the limit passes, and the child
    // is killed too when this process dies first (an interrupted grader leaves no loop behind).
    double time_limit = 0.0;
    // Bytes of output kept; past them the pipe is closed (a child that goes on writing gets
    // EPIPE, or dies of SIGPIPE), and with a time limit the child's group is ended at once
    // (`cut_off`): one that ignores SIGPIPE does not print on until the limit. 0: all.
    std::size_t max_output = 0;
    bool capture_stderr = true;  // the child's standard error into `output` too, else inherited
    // The child always starts with its standard input on /dev/null and every descriptor but
    // its output (and the verdict channel) closed; with a time limit, in a group of its own
    // that is killed as a whole when it ends, and any process it left behind is ended (this
    // process adopts them: PR_SET_CHILD_SUBREAPER) before the result is returned.
    SandboxLimits sandbox;
    std::size_t max_verdict = 64 * 1024;  // bytes of the verdict kept
};

struct SubprocessResult {
    bool started = false;  // false: no pipe or no fork; `error` says which ("pipe: …")
    std::string error;
    int wait_status = 0;     // as waitpid(2) gives it: test with exited(), exit_code() …
    bool timed_out = false;  // killed at the time limit
    std::string output;      // standard output (and error), at most max_output bytes
    bool truncated = false;  // more output came than max_output
    bool cut_off = false;    // ended (SIGKILL) for writing past max_output (with a time limit)
    double seconds = 0.0;    // from just before the fork to the child's end
    // The verdict channel (run_with_verdict): `verdict` is what followed the token, when the
    // channel began with it; `verdict_given` says whether it did, `verdict_forged` whether
    // something else was written there.
    bool verdict_given = false, verdict_forged = false;
    std::string verdict;

    bool exited() const;
    int exit_code() const;  // the exit status when exited(), else -1
    bool signaled() const;
    int signal() const;  // the signal that ended it when signaled(), else 0
    // The status as a shell gives it: the exit status, 128 + the signal, or 127 when the child
    // did not start (or the program could not be run).
    int shell_status() const;
};

// Runs the program args[0] (searched on PATH when it has no slash) with args. When it cannot
// be run, the child writes "cannot run PROGRAM" to its standard error and exits with 127.
SubprocessResult run_subprocess(const std::vector<std::string>& args,
                                const SubprocessOptions& options = {});
// Runs `body` in a forked child, which then exits with body's return value (after flushing
// stdio); nothing is exec'd, so the child has this process's state at the fork.
SubprocessResult run_in_subprocess(const std::function<int()>& body,
                                   const SubprocessOptions& options = {});

// Runs `body` in a forked child with a verdict channel (the child moves it to a descriptor
// number of its own drawing and closes the rest but its output); `body` runs in the sandbox.
SubprocessResult run_with_verdict(const std::function<int(const VerdictChannel&)>& body,
                                  const SubprocessOptions& options = {});

// A program run to its end, its standard output and error appended to `output`: the shell
// status (the exit status, 128 + a signal, 127 when it could not be started).
int run_program(const std::vector<std::string>& args, std::string& output);

}  // namespace shadelab::exercises
