// Trace files: the compact, versioned binary format (.sltrace) for traces of any size and a
// JSON export for small ones. Every field, its units and its notation: docs/trace-format.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>

#include "shadelab/trace.h"

namespace shadelab::formats {

inline constexpr std::uint32_t kTraceFormatVersion = 2;  // the version this build reads and writes

// Writes `trace` to `file` (binary), through a temporary file and a rename (output_file.h):
// a failed write leaves an existing file untouched. Throws InputError(MissingFile) if it
// cannot be written.
void write_trace(const std::filesystem::path& file, const Trace& trace);

// Reads and validates a binary trace. A file that is not a trace, is truncated, holds a
// newer version, fails its checksum or refers to records that do not exist gets an
// InputError naming the file, the section and the problem; never a crash.
Trace read_trace(const std::filesystem::path& file);
// The same from bytes in memory; `label` names them in messages.
Trace parse_trace(const std::uint8_t* data, std::size_t size, const std::string& label);

// Writes the trace as one JSON document (every record, field names as in trace.h).
// Refuses (InputError LimitExceeded) beyond `max_pixels` pixel records: use a region.
void export_trace_json(const Trace& trace, std::ostream& out, std::uint64_t max_pixels = 200000);

}  // namespace shadelab::formats
