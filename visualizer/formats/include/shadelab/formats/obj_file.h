// Wavefront OBJ meshes, read with tinyobjloader into shadelab::Mesh (positions, triangles and,
// when the file gives them consistently, per-vertex normals). See docs/scene-format.md.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "shadelab/geometry.h"

namespace shadelab::formats {

// Reads the `v`, `vn` and `f` lines of an OBJ file; texture coordinates, groups and
// materials are ignored.
// - Faces must be triangles: a face with any other number of vertices is an error
//   (BadGeometry) naming its line, because the choice of diagonal changes what Gouraud
//   shading interpolates and should be the author's (triangulate on export).
// - Normals are kept only when every face corner names one and each vertex is always paired
//   with the same normal; otherwise Mesh::normals is empty and the normals are averaged
//   from the faces (normals.h), as the lecture does.
// - Errors name the file and the OBJ line: "models/x.obj:118: ...": a missing file
//   (MissingFile), a coordinate that is not a number (ParseError) or not finite as a float
//   (BadGeometry), a vertex, normal or texture index that is 0, out of range or (relative)
//   before the first record (BadReference), a NUL byte (ParseError), no triangles
//   (BadGeometry). A leading UTF-8 byte order mark is skipped.
// Degenerate (zero-area) triangles are kept: the rasterizer handles them.
Mesh load_obj(const std::filesystem::path& file);

// The same from text already in memory; `label` names the text in messages ("LABEL:LINE: ...").
Mesh parse_obj(std::string_view obj_text, const std::string& label);

}  // namespace shadelab::formats

namespace shadelab {
using formats::load_obj;
using formats::parse_obj;
}  // namespace shadelab
