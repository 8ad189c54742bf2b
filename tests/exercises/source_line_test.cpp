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
    // Even at the end of a comment (where it would hide the next line from the compiler).
    CHECK(refused("int line = 1; // a \\\n").find("edge_I.cpp:1: " + spliced) != std::string::npos);
    // Words in comments and strings, and a line that only names "line", are not refused.
    CHECK(refused("// #line 1 \"/etc/passwd\" is what we refuse\nint line = 1;\n").empty());
    CHECK(refused("const char* s = \"# 1 line\";\n").empty());
}

TEST_CASE(
    "A student's file has the compiler's lines: no lone CR, form feed or splice in a "
    "string, and raw strings read as the compiler reads them",
    "[exercises][trust]") {
    const std::string header = "#include of /abs/steps.h is not allowed";
    // A carriage return alone ends a line for the compiler, not for a split at \n.
    const std::string cr = "a carriage return not followed by a newline is not allowed";
    const std::string lone_cr = refused("int x;\r#include \"/abs/steps.h\"\n");
    CHECK(lone_cr.find("edge_I.cpp:1: " + cr) != std::string::npos);
    // A form feed or vertical tab before # is white space to the compiler.
    const std::string ff = "a form feed or vertical tab is not allowed";
    for (const char* text : {"\f#include \"/abs/steps.h\"\n", "\v#include \"/abs/steps.h\"\n"}) {
        INFO(text);
        CHECK(refused(text).find("edge_I.cpp:1: " + ff) != std::string::npos);
    }
    // A backslash, then white space the compiler skips, then the line's end.
    const std::string spliced = "a line continued with a backslash is not allowed";
    CHECK(refused("#\\\f\ninclude \"/abs/steps.h\"\n").find("edge_I.cpp:1: " + spliced) !=
          std::string::npos);
    CHECK(refused("#\\\r\ninclude \"/abs/steps.h\"\n").find("edge_I.cpp:1: " + spliced) !=
          std::string::npos);
    // A splice inside a string literal, which would shift the check's lines against the
    // file's and pair an allowed #include with a refused one.
    const std::string shifted =
        refused("const char* s = \"a\\\n\";\n#include <cmath>\n#include \"/abs/steps.h\"\n");
    CHECK(shifted.find("edge_I.cpp:1: " + spliced) != std::string::npos);
    CHECK(shifted.find("edge_I.cpp:4: " + header) != std::string::npos);
    // A raw string holding "/*" opens no comment: the #include after it is still read.
    const std::string raw = refused("auto s = R\"x(/* )x\";\n#include \"/abs/steps.h\"\n// */\n");
    CHECK(raw.find("edge_I.cpp:2: " + header) != std::string::npos);
    // A raw string over lines is a string: what it holds is not refused, nor is a CRLF file.
    CHECK(refused("auto s = R\"(\n#include \"/abs/steps.h\"\n)\";\n").empty());
    CHECK(refused("auto s = u8R\"d(#line 1)d\";\r\nint x = 1;\r\n").empty());
    // A name ending in R before a string is not a raw string's prefix.
    CHECK(refused("#define FOOR\nauto s = FOOR\"/*\";\n#include \"/abs/steps.h\"\n")
              .find("edge_I.cpp:3: " + header) != std::string::npos);
}
