// What a student's file may not write so that the compiler's messages, which reach the
// feedback, quote another file: #line and line markers (`#line 1 "/etc/passwd"` has the
// compiler name that file and print its lines under each error), and what would hide a
// directive or a name from the check: a line continued by a backslash, the digraph %:.
#include <catch2/catch.hpp>

#include <string>

#include "shadelab/grading/exercise_list.h"
#include "shadelab/grading/source_check.h"

using shadelab::Language;
using shadelab::exercises::ExerciseEntry;
using shadelab::exercises::refused_text;

namespace {

std::string refused(const std::string& text) {
    ExerciseEntry e;
    e.name = "edge_I";
    e.functions = {"edge_I"};
    return refused_text(text, "edge_I.cpp", e, Language::English);
}

}  // namespace

TEST_CASE("A student's file may not name another file in the compiler's messages",
          "[exercises][trust]") {
    const std::string line_refused =
        "#line (or a line marker # N \"file\") is not allowed in an exercise: it would have "
        "the compiler's messages quote another file";
    CHECK(refused("#line 1 \"/etc/passwd\"\nint x = ;\n") ==
          "edge_I.cpp is refused before it is built:\n  edge_I.cpp:1: " + line_refused + "\n");
    CHECK(refused("int a;\n  #  line 7\n").find("edge_I.cpp:2: " + line_refused) !=
          std::string::npos);
    CHECK(refused("# 1 \"/etc/passwd\"\n").find("edge_I.cpp:1: " + line_refused) !=
          std::string::npos);
    CHECK(refused("%:line 1 \"/etc/passwd\"\n").find("edge_I.cpp:1: " + line_refused) !=
          std::string::npos);
    // The digraph of # does not hide an #include either.
    CHECK(refused("%:include \"/dev/stdin\"\n")
              .find("edge_I.cpp:1: #include of /dev/stdin is not allowed") != std::string::npos);
    // A directive or a name split over two lines by a backslash.
    const std::string spliced = "a line continued with a backslash is not allowed in an exercise";
    CHECK(refused("#\\\ninclude \"/dev/stdin\"\n").find("edge_I.cpp:1: " + spliced) !=
          std::string::npos);
    CHECK(refused("#li\\\nne 1 \"/etc/passwd\"\n").find("edge_I.cpp:1: " + spliced) !=
          std::string::npos);
    CHECK(
        refused("auto f = shadelab::interpolate_\\  \nedge;\n").find("edge_I.cpp:1: " + spliced) !=
        std::string::npos);
    // Words in comments and strings, and a line that only names "line", are not refused.
    CHECK(refused("// #line 1 \"/etc/passwd\" is what we refuse\nint line = 1; // a \\\n").empty());
    CHECK(refused("const char* s = \"# 1 line\";\n").empty());
}
