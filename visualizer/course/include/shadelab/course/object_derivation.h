// The derivations of an object record and of a triangle record, which the algorithms'
// derivations (shadelab/derivation.h: pixel, scanline, vertex, lighting) leave to their
// readers; written here once for the player's formula panel and a lesson's derivation_text.
// Two forms: a step's (what the player shows when it stops at that object or triangle) and
// the record's in full (what a lesson step naming it shows, as `shadelab lesson show` prints).
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/derivation.h"
#include "shadelab/trace.h"

namespace shadelab::course {

enum class DerivationForm {
    Step,    // object: its counts in one line; triangle: each corner's first line, then the
             // lighting of its one evaluation (flat shading)
    Record,  // object: what was drawn of it, then its first triangle in full; triangle: its
             // corners named, the lighting, then each corner's derivation
};

// The object record whose triangles include triangle record `triangle` (kNone: none).
std::uint32_t object_of_triangle(const Trace& trace, std::uint32_t triangle);

// Object record `object` (an index into trace.objects) and triangle record `triangle`.
std::vector<DerivationLine> derive_object_lines(const Trace& trace, std::uint32_t object,
                                                const DerivationOptions& options,
                                                DerivationForm form);
std::vector<DerivationLine> derive_triangle_lines(const Trace& trace, std::uint32_t triangle,
                                                  const DerivationOptions& options,
                                                  DerivationForm form);

}  // namespace shadelab::course
