// A lecture's bookmarks (bookmarks.h): the file beside the scene or trace, read with the
// project's JSON reader, written atomically; the list in step order and the jumps.
#include "shadelab/app/bookmarks.h"

#include <algorithm>

#include "shadelab/app/player.h"
#include "shadelab/formats/input_files.h"
#include "shadelab/formats/json_reader.h"
#include "shadelab/formats/output_file.h"
#include "shadelab/formats/read_file.h"

namespace shadelab::app {

namespace fs = std::filesystem;
using namespace formats::json_reader;

namespace {

constexpr long long kMaxStep = (1LL << 53) - 1;  // a JSON number exact in every reader

void check_version(const Context& ctx, const json& root) {
    const auto v = root.find("shadelab_bookmarks");
    if (v == root.end())
        ctx.fail(ErrorCode::MissingKey, "/shadelab_bookmarks",
                 "missing key, not a bookmarks file: expected \"shadelab_bookmarks\": " +
                     std::to_string(kBookmarksFormatVersion));
    const long long version = read_int(ctx, Node{*v, "/shadelab_bookmarks"}, 1, 1LL << 30, nullptr);
    if (version > kBookmarksFormatVersion)
        ctx.fail(ErrorCode::UnsupportedVersion, "/shadelab_bookmarks",
                 "version " + std::to_string(version) +
                     " is newer than this build reads, expected at most " +
                     std::to_string(kBookmarksFormatVersion));
}

}  // namespace

fs::path bookmarks_file_for(const fs::path& opened) {
    fs::path f = opened;
    f.replace_extension(".bookmarks.json");
    return f;
}

std::string bookmarks_json(const std::vector<Bookmark>& marks) {
    std::string out = "{\n  \"shadelab_bookmarks\": " + std::to_string(kBookmarksFormatVersion) +
                      ",\n  \"bookmarks\": [";
    for (std::size_t i = 0; i < marks.size(); ++i) {
        const json one = {{"name", marks[i].name}, {"step", marks[i].step}, {"at", marks[i].at}};
        out += (i ? ",\n    " : "\n    ") + one.dump();
    }
    out += marks.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

std::vector<Bookmark> parse_bookmarks(std::string_view text, const std::string& file_label) {
    const Context ctx{file_label, {}};
    const json document =
        parse_json(text, file_label, {8, "the bookmarks' nesting (shadelab/app/bookmarks.h)"});
    const Node root{document, ""};
    if (!document.is_object()) ctx.wrong_type(root, "an object {\"shadelab_bookmarks\": 1, …}");
    check_version(ctx, document);
    const ObjectView top(ctx, root, {"shadelab_bookmarks", "bookmarks"});
    const Node list = top.require("bookmarks", "an array of {\"name\", \"step\", \"at\"}");
    require_array(ctx, list, 0, "an array of {\"name\", \"step\", \"at\"}");
    if (list.value.size() > kMaxBookmarks)
        ctx.fail(ErrorCode::LimitExceeded, "/bookmarks",
                 std::to_string(list.value.size()) + " bookmarks, expected at most " +
                     std::to_string(kMaxBookmarks) +
                     " (kMaxBookmarks in shadelab/app/bookmarks.h)");
    std::vector<Bookmark> out;
    for (std::size_t i = 0; i < list.value.size(); ++i) {
        const Node n = element(list, i);
        if (!n.value.is_object()) ctx.wrong_type(n, "an object {\"name\", \"step\", \"at\"}");
        const ObjectView b(ctx, n, {"name", "step", "at"});
        Bookmark m;
        const Node name = b.require("name", "a string");
        m.name = read_string(ctx, name, false);
        if (m.name.size() > kMaxBookmarkNameBytes)
            ctx.fail(ErrorCode::LimitExceeded, name.pointer,
                     "a name of " + std::to_string(m.name.size()) + " bytes, expected at most " +
                         std::to_string(kMaxBookmarkNameBytes) +
                         " (kMaxBookmarkNameBytes in shadelab/app/bookmarks.h)");
        m.step = std::uint64_t(
            read_int(ctx, b.require("step", "a step number (0 is the first step)"), 0, kMaxStep));
        m.at = read_string(ctx, b.require("at", "the step's name, e.g. \"pixel (20, 14)\""));
        for (std::size_t j = 0; j < out.size(); ++j)
            if (out[j].step == m.step)
                ctx.fail(ErrorCode::BadReference, child_pointer(n.pointer, "step"),
                         "step " + std::to_string(m.step) + " is bookmarked twice, also at " +
                             child_pointer(element(list, j).pointer, "step") +
                             ": expected one bookmark per step");
        out.push_back(std::move(m));
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Bookmark& a, const Bookmark& b) { return a.step < b.step; });
    return out;
}

std::vector<Bookmark> read_bookmarks(const fs::path& file) {
    const std::string text =
        formats::read_whole_file(file, file.string(),
                                 {"bookmarks", kMaxBookmarksFileBytes,
                                  "kMaxBookmarksFileBytes in shadelab/app/bookmarks.h"});
    formats::forget_input(file);  // the player's own file, written again when saved
    return parse_bookmarks(text, file.string());
}

void write_bookmarks(const fs::path& file, const std::vector<Bookmark>& marks) {
    formats::refuse_overwriting_input(file, "the bookmarks");
    formats::write_output_file(file, bookmarks_json(marks));
}

BookmarkList load_bookmarks(const fs::path& opened, const Player& p) {
    BookmarkList list;
    list.file = bookmarks_file_for(opened);
    std::error_code ec;
    if (!fs::exists(list.file, ec)) return list;
    list.marks = read_bookmarks(list.file);
    for (std::size_t i = 0; i < list.marks.size(); ++i)
        if (list.marks[i].step >= p.step_count())
            throw InputError(ErrorCode::BadReference, list.file.string(),
                             "the bookmark \"" + list.marks[i].name + "\" is at step " +
                                 std::to_string(list.marks[i].step) + ", expected a step of " +
                                 opened.string() + " (0.." +
                                 std::to_string(p.step_count() ? p.step_count() - 1 : 0) + ")");
    return list;
}

void mark_step(BookmarkList& list, const Player& p, const std::string& name) {
    Bookmark m{name, p.step_index(), to_string(p.current_name())};
    const auto at = std::lower_bound(list.marks.begin(), list.marks.end(), m.step,
                                     [](const Bookmark& b, std::uint64_t k) { return b.step < k; });
    if (at != list.marks.end() && at->step == m.step)
        *at = std::move(m);
    else
        list.marks.insert(at, std::move(m));
    list.unsaved = true;
}

int bookmark_beside(const BookmarkList& list, std::uint64_t k, int dir) {
    if (dir > 0) {
        for (std::size_t i = 0; i < list.marks.size(); ++i)
            if (list.marks[i].step > k) return int(i);
    } else {
        for (std::size_t i = list.marks.size(); i-- > 0;)
            if (list.marks[i].step < k) return int(i);
    }
    return -1;
}

int bookmark_at(const BookmarkList& list, std::uint64_t k) {
    for (std::size_t i = 0; i < list.marks.size(); ++i)
        if (list.marks[i].step == k) return int(i);
    return -1;
}

std::string go_to_bookmark(Player& p, const Bookmark& b) {
    p.seek(b.step);
    const std::string now = to_string(p.current_name());
    if (now == b.at) return "";
    return "the bookmark \"" + b.name + "\" marked " + b.at + " at step " + std::to_string(b.step) +
           "; that step is now " + now + " (the scene changed)";
}

}  // namespace shadelab::app
