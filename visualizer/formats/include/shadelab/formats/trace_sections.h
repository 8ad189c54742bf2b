// The record sections of a trace file, in file order (docs/trace-format.md, "Binary layout"):
// the one list the writer and the reader walk (trace_file.cpp), and that tests comparing two
// traces walk, so a section added here is written, read and compared everywhere.
#pragma once

#include <cstdint>

#include "shadelab/trace.h"

namespace shadelab::formats {

// A section's tag in the file: its four letters read as a little-endian u32 ("PIXL").
constexpr std::uint32_t trace_section_tag(const char (&s)[5]) {
    return std::uint32_t(s[0]) | std::uint32_t(s[1]) << 8 | std::uint32_t(s[2]) << 16 |
           std::uint32_t(s[3]) << 24;
}

// Calls f(tag, name, vector) for each record section of `t` (a Trace or a const Trace) in file
// order. The header (HEAD) comes before them in the file and is not one of them.
template <class TraceT, class F>
void for_each_section(TraceT& t, F&& f) {
    f(trace_section_tag("MATL"), "materials", t.materials);
    f(trace_section_tag("LGHT"), "lights", t.lights);
    f(trace_section_tag("OBJS"), "objects", t.objects);
    f(trace_section_tag("NORM"), "normals", t.normals);
    f(trace_section_tag("CONT"), "contributions", t.contributions);
    f(trace_section_tag("VERT"), "vertices", t.vertices);
    f(trace_section_tag("LITE"), "lightings", t.lightings);
    f(trace_section_tag("LTRM"), "light_terms", t.light_terms);
    f(trace_section_tag("TRIS"), "triangles", t.triangles);
    f(trace_section_tag("SCAN"), "scanlines", t.scanlines);
    f(trace_section_tag("PIXL"), "pixels", t.pixels);
    f(trace_section_tag("COMP"), "composites", t.composites);
}
inline constexpr std::uint32_t kTraceSectionCount = 13;  // HEAD + the twelve above

}  // namespace shadelab::formats
