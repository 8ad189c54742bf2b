// Trace files: the compact, versioned binary format (.sltrace) for traces of any size and a
// JSON export for small ones. Every field, its units and its notation: docs/trace-format.md.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>

#include "shadelab/trace.h"

namespace shadelab::formats {

// The version this build writes, and the newest it reads; it also reads every version from
// kOldestTraceFormatVersion on (docs/trace-format.md, "Version policy").
inline constexpr std::uint32_t kTraceFormatVersion = 4;
inline constexpr std::uint32_t kOldestTraceFormatVersion = 2;
// The zstd level write_trace uses unless told otherwise (chosen by measurement,
// docs/performance.md "Trace size and seeking"), and the highest it takes.
inline constexpr int kTraceCompressionLevel = 3;
inline constexpr int kMaxTraceCompressionLevel = 19;
// The most bytes of records a trace file may declare in all (what reading it allocates): a
// frame that decompresses beyond it is refused (LimitExceeded) before it is unpacked.
inline constexpr std::uint64_t kMaxTraceReadBytes = 16ull << 30;  // 16 GiB

struct TraceWriteOptions {
    int level = kTraceCompressionLevel;  // zstd level 1..19; 0 stores records as they are
    // 3: the same bytes checksummed as before version 4; 2: the layout before, never compressed
    std::uint32_t version = kTraceFormatVersion;
};

// What a trace file held besides the trace: its version and each section's bytes in the file.
struct TraceFileInfo {
    std::uint32_t version = 0;
    std::uint64_t file_bytes = 0;
    // The stored bytes of each section (not its section header), in file order: header,
    // materials, lights, objects, normals, contributions, vertices, lightings, light_terms,
    // triangles, scanlines, pixels, composites.
    std::array<std::uint64_t, 13> stored{};
};

// Writes `trace` to `file` (binary), through a temporary file and a rename (output_file.h):
// a failed write leaves an existing file untouched. Returns the file's size in bytes. Throws
// InputError(MissingFile) if it cannot be written, BadArgument for a version or level it
// does not write.
std::uint64_t write_trace(const std::filesystem::path& file, const Trace& trace,
                          const TraceWriteOptions& options = {});

// Reads and validates a binary trace. A file that is not a trace, is truncated, holds a
// newer version, fails its checksum, holds damaged compressed records or refers to records
// that do not exist gets an InputError naming the file, the section and the problem; never a
// crash. `info`, when given, receives the version and the sections' sizes in the file.
Trace read_trace(const std::filesystem::path& file, TraceFileInfo* info = nullptr);
// The same from bytes in memory; `label` names them in messages.
Trace parse_trace(const std::uint8_t* data, std::size_t size, const std::string& label,
                  TraceFileInfo* info = nullptr);

// Writes the trace as one JSON document (every record, field names as in trace.h).
// Refuses (InputError LimitExceeded) beyond `max_records` records in all (the header and every
// record of every section, each one JSON object of the document), counted before anything is
// built: use a region. A document that still finds no memory is refused the same way.
void export_trace_json(const Trace& trace, std::ostream& out, std::uint64_t max_records = 200000);

}  // namespace shadelab::formats
