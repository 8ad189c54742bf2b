// Scene files: versioned JSON ("format": "shadelab-scene", "version": 1) read into the plain
// scene model of shadelab/scene.h. The schema, its defaults and ranges: docs/scene-format.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "shadelab/scene.h"

namespace shadelab::formats {

inline constexpr int kSceneFormatVersion = 1;                 // the newest version this build reads
inline constexpr int kMaxImageSize = 8192;                    // image width and height, pixels
inline constexpr int kMaxSphereStacks = 1024;                 // UV-sphere stacks and slices
inline constexpr int kMaxPlaneDivisions = 512;                // plane subdivisions per side
inline constexpr std::size_t kMaxSceneTriangles = 4'000'000;  // over all objects
inline constexpr std::uintmax_t kMaxSceneFileBytes = 64u << 20;  // 64 MiB of JSON
inline constexpr std::size_t kMaxJsonDepth = 64;  // nested arrays and objects (a scene needs 5)

// Reads and validates a scene file. Relative OBJ paths are resolved against the scene
// file's directory. The file's path, as given, is the place in error messages.
// Throws InputError on any problem; never returns a half-built scene. Every message reads
//     FILE: /json/pointer: problem, expected X, got Y
// (JSON syntax errors: FILE:LINE:COLUMN: ...; OBJ contents: OBJ:LINE: ...).
Scene load_scene(const std::filesystem::path& file);

// The same from text already in memory. `file_label` names the text in messages;
// `base_dir` resolves relative OBJ paths.
Scene parse_scene(std::string_view json_text, const std::string& file_label,
                  const std::filesystem::path& base_dir);

}  // namespace shadelab::formats

// Also reachable from namespace shadelab; both spellings work.
namespace shadelab {
using formats::load_scene;
using formats::parse_scene;
}  // namespace shadelab
