// The files a command read in its run, so that no output of the run replaces one of them.
// The readers note each file they open (the scene and OBJ readers, the trace reader, the
// lesson reader, the figure spec and table readers), a command notes the files others read
// for it (the student's sources, which the compiler reads), and before it writes anything a
// command asks refuse_overwriting_input for each file it will write. Files are compared by
// their filesystem identity (device and inode), so a symbolic link or a path through ../ is
// the same file as its target.
#pragma once

#include <filesystem>
#include <string>

namespace shadelab::formats {

// Notes `file` as read in this run; `what` describes it in a refusal ("the scene file").
// A file that does not exist (yet) is not noted; one noted again keeps its first description.
void note_input(const std::filesystem::path& file, const std::string& what);
// Throws InputError(BadArgument) naming `option` ("--out"), the output and the input when
// `output` is a file noted as read: "'OUT' is the scene file ('IN'), expected another file
// name: the output would replace it". A device or a FIFO (/dev/null) is written, not replaced,
// and never refused.
void refuse_overwriting_input(const std::filesystem::path& output, const std::string& option);
// Forgets `file` as read (a file a command reads and then writes again on purpose: the
// player's bookmarks); the other files noted stay.
void forget_input(const std::filesystem::path& file);
// Forgets every file noted (a test's own run).
void forget_inputs();

}  // namespace shadelab::formats
