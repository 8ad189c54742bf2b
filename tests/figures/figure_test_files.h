// Files the figure tests write and read back: a file's bytes, an SVG's text layer, a figure
// spec written out to be loaded, and the check that failed requests leave the file they named
// untouched and no temporary file behind (outputs go through a temporary file and a rename).
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace shadelab::test {

inline std::string read_file_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The SVG's text layer: every <text> element's content, in order.
inline std::vector<std::string> svg_texts(const std::filesystem::path& svg) {
    const std::string s = read_file_text(svg);
    std::vector<std::string> out;
    const std::regex text("<text[^>]*>([^<]*)</text>");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), text); it != std::sregex_iterator();
         ++it)
        out.push_back((*it)[1].str());
    return out;
}

// Writes `text` to `file` and returns `file` (a figure spec to load, a file to keep).
inline std::filesystem::path write_text_file(const std::filesystem::path& file,
                                             const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    REQUIRE(out.good());
    return file;
}

// Does any of `texts` contain `want`?
inline bool has_text(const std::vector<std::string>& texts, const std::string& want) {
    for (const std::string& t : texts)
        if (t.find(want) != std::string::npos) return true;
    return false;
}

// A file that failed requests name as their output: dir/kept-NAME/kept.pdf holding
// kKeptContents, alone in its directory (other tests, run at the same time, write theirs
// into dir).
inline constexpr const char* kKeptContents = "the old contents";
inline std::filesystem::path make_kept_file(const std::filesystem::path& dir,
                                            const std::string& name) {
    const std::filesystem::path own = dir / ("kept-" + name);
    std::filesystem::create_directories(own);
    const std::filesystem::path keep = own / "kept.pdf";
    write_text_file(keep, kKeptContents);
    return keep;
}

// After failed requests: the kept file still holds what make_kept_file wrote, and its
// directory holds no temporary file (a name with ".tmp" in it) left by a failed write.
inline void check_kept_file_untouched(const std::filesystem::path& keep) {
    CHECK(read_file_text(keep) == kKeptContents);
    for (const auto& e : std::filesystem::directory_iterator(keep.parent_path())) {
        INFO("left in the directory: " << e.path().string());
        CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
    }
}

}  // namespace shadelab::test
