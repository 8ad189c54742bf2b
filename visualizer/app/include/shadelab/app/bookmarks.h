// A lecture's bookmarks: steps of a render marked while preparing (B), named, kept beside the
// scene or trace in a small JSON file the lecturer can share (`<scene>.bookmarks.json`), and
// stepped through in order (] and [). The file, its reader (every problem named with the file,
// the JSON place and what was expected) and its writer (atomic, never over an input); the
// list's order and jumps. No window: the popups are bookmark_panel.cpp's.
//
//     {"shadelab_bookmarks": 1,
//      "bookmarks": [{"name": "I_a on row 14", "step": 123,
//                     "at": "scanline y = 14 of triangle 0 of object 0"}]}
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::app {

class Player;

inline constexpr int kBookmarksFormatVersion = 1;  // the newest "shadelab_bookmarks" read
inline constexpr std::size_t kMaxBookmarksFileBytes = 1 << 20;
inline constexpr std::size_t kMaxBookmarks = 10000;
inline constexpr std::size_t kMaxBookmarkNameBytes = 400;

struct Bookmark {
    std::string name;        // the lecturer's words
    std::uint64_t step = 0;  // the step number in the trace
    std::string at;          // that step named by meaning (to_string(StepName)), as a check
    bool operator==(const Bookmark&) const = default;
};

// The bookmarks of the file open in the player, in step order (one per step).
struct BookmarkList {
    std::filesystem::path file;  // where they are kept (empty: nothing open from a file)
    std::vector<Bookmark> marks;
    bool unsaved = false;  // changed since read or written
    // Why `file` could not be read (then it is never written over: the lecturer mends it).
    std::string problem;
};

// Where the bookmarks of `opened` are kept: beside it, "four_spheres.json" →
// "four_spheres.bookmarks.json", "t.sltrace" → "t.bookmarks.json".
std::filesystem::path bookmarks_file_for(const std::filesystem::path& opened);

// The file's text as it is written (a version, then one bookmark a line), and read back.
// parse_bookmarks throws InputError naming `file_label`, the JSON place and the problem:
//     a.bookmarks.json: /bookmarks/1/step: expected a whole number in [0, 9007199254740991], …
// Two bookmarks of one step are refused (naming both places).
std::string bookmarks_json(const std::vector<Bookmark>& marks);
std::vector<Bookmark> parse_bookmarks(std::string_view text, const std::string& file_label);
// Reads `file` (a regular file of at most kMaxBookmarksFileBytes; throws InputError).
std::vector<Bookmark> read_bookmarks(const std::filesystem::path& file);
// Writes through a temporary file renamed over the old one; refuses a file read as an input of
// this run (the scene itself). Throws InputError.
void write_bookmarks(const std::filesystem::path& file, const std::vector<Bookmark>& marks);

// The bookmarks kept for `opened` in the player `p`: none when there is no such file; throws
// InputError for a file that cannot be read or names a step past the trace's last.
BookmarkList load_bookmarks(const std::filesystem::path& opened, const Player& p);

// Marks `p`'s current step as `name` (renames the mark already there), keeping step order.
void mark_step(BookmarkList& list, const Player& p, const std::string& name);
// The index of the first bookmark after (dir > 0) or before (dir < 0) step k; -1 when none.
int bookmark_beside(const BookmarkList& list, std::uint64_t k, int dir);
// The index of the bookmark at step k, or -1.
int bookmark_at(const BookmarkList& list, std::uint64_t k);
// Seeks `p` to bookmark `b`. Returns "" or, when the step no longer is what was marked (the
// scene changed), a message saying so; the player is then at the bookmark's step number.
std::string go_to_bookmark(Player& p, const Bookmark& b);

}  // namespace shadelab::app
