// The temporary files output_file.cpp writes before renaming them over their outputs: those
// being written now, removed if SIGINT, SIGTERM or SIGHUP ends the process, and those a process
// that no longer runs left behind (SIGKILL cannot be handled), removed by the next writer of
// the same output.
#pragma once

#include <filesystem>
#include <string>

namespace shadelab::formats::detail {

// Keeps the name of one temporary file in a fixed table while the object lives. On the first
// use it installs a handler for SIGINT, SIGTERM and SIGHUP where the program has none of its
// own (a signal it ignores or handles stays so): the handler removes every temporary of the
// table, using only async-signal-safe calls, then ends the process by the same signal.
// Created before the file is, destroyed after it was renamed or removed.
class LiveTemporary {
public:
    explicit LiveTemporary(const std::filesystem::path& temp);
    ~LiveTemporary();
    LiveTemporary(const LiveTemporary&) = delete;
    LiveTemporary& operator=(const LiveTemporary&) = delete;

private:
    int slot_ = -1;  // -1: not kept (the table was full, or the name too long)
};

// Removes from `dir` the temporaries of the output named `name` (".NAME.tmp-PID-N", NAME cut
// as write_output_file cuts it) whose process PID no longer runs. Temporaries of running
// processes, of this one, and of other outputs are left. Failures are ignored.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& name);

}  // namespace shadelab::formats::detail
