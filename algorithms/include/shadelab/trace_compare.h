// Two traces of the same scene compared record by record: the reference's and a render whose
// step functions differ (a student's StepFunctions table, steps.h). The grader turns the first
// difference into feedback; the visualizer seeks both players to it and marks the pixels whose
// colours differ. Plain data only: the words around it (and their language) are the caller's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/raster.h"
#include "shadelab/trace.h"

namespace shadelab {

// Agreement of two recorded numbers: |got − want| <= 1e-5 + 1e-4 |want| per component; NaN
// never agrees, an infinity only with itself. A function that writes the same formula in
// another order may differ in the last bits: that is not a difference.
bool values_agree(float want, float got);
bool values_agree(glm::vec3 want, glm::vec3 got);
// A number as the comparison prints it: 6 significant digits ("%.6g"), NaN and ±inf by name;
// a vector as "(x, y, z)".
std::string format_value(float v);
std::string format_value(glm::vec3 v);

// The stages of a render, in the order they are compared.
enum class CompareStage : std::uint8_t { VertexNormals, Vertices, Triangles, Scanlines, Pixels };
std::string_view to_string(CompareStage s);  // "vertex normals", "vertices", … "pixels"

// One field of a record that differs, both values as format_value prints them (integers in
// decimal). `field` names it in the lecture's notation ("I_a", "x_b", "cos^n α", …).
struct FieldDifference {
    std::string field, want, got;
};

// The first record of the render that differs, and where it is.
struct TraceDifference {
    CompareStage stage = CompareStage::VertexNormals;
    // The stage's records differ in number (the fields then say how many): no record to show.
    bool record_count = false;
    // The step as both traces name it: a mesh vertex (vertex normals, vertices), a mesh
    // triangle, a scanline (its row and mesh triangle) or a pixel (its column and row); none
    // for a record count or a clip vertex (which has no mesh vertex).
    std::optional<StepName> step;
    std::uint32_t clip_vertex = kNone;  // vertices: the clip vertex record, when it is one
    // The differing record in each trace (kinds Normals, Vertices, Triangles, Scanlines or
    // Pixels); RecordKind::None for a record count. A player seeks to these.
    RecordRef want_record, got_record;
    // Scanlines and pixels: the row's y_p and half (0 upper, 1 lower); pixels: x_p and the
    // mesh triangle the pixel is drawn for.
    float x_p = 0.0f, y_p = 0.0f;
    std::uint16_t half = 0;
    StepName triangle;
    std::vector<FieldDifference> fields;  // in the record's order (lighting terms first)
    int differing_records = 0;            // records of that stage that differ (1 for normals)
    // The reference's derivation at that record, as `shadelab trace show` prints it (English,
    // 3 decimals): the vertex, the face's lighting, the scanline or the pixel.
    std::vector<std::string> derivation;
};

// Walks both traces stage by stage (vertex normals, vertices and their lightings, triangles,
// scanlines row by row, pixels column by column) and returns the first record whose fields
// differ, or nothing when the traces agree. A span that ends one pixel sooner because x_a
// moved in its last bits is not a difference: pixels are compared where both spans have one.
std::optional<TraceDifference> compare_traces(const Trace& want, const Trace& got);

// The pixels whose colours differ: one byte per pixel, 1 where the two linear colours do not
// agree (values_agree, the rule of every comparison here). The one count of differing pixels:
// the grader's message, its side-by-side image and the window's side by side all take it.
// Both are width × height colours, row-major; an empty result when their sizes differ.
std::vector<std::uint8_t> differing_pixels(std::span<const glm::vec3> want,
                                           std::span<const glm::vec3> got);

// Reference | candidate | the reference dimmed with the differing pixels (differing_pixels)
// in magenta, each scaled up by a whole factor to at least 240 pixels high, with 4-pixel
// grey gaps. `differing`, when given, receives how many pixels differ.
Image side_by_side(const Image& want, const Image& got, std::size_t* differing = nullptr);

}  // namespace shadelab
