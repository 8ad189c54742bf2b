// The binary trace format. Layout (little-endian):
//   "SLTRACE\0"  u32 version  u32 section count
//   per section: u32 tag  u32 record size  u64 record count  then the records as in memory
//   u64 FNV-1a checksum of every byte before it
// Sections come in a fixed order (HEAD MATL LGHT OBJS NORM CONT VERT LITE LTRM TRIS SCAN PIXL
// COMP).
#include "shadelab/formats/trace_file.h"

#include <array>
#include <bit>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <string_view>
#include <vector>

#include "shadelab/error.h"
#include "shadelab/formats/output_file.h"

namespace shadelab::formats {

static_assert(std::endian::native == std::endian::little, "the trace format is little-endian");

namespace {

constexpr char kMagic[8] = {'S', 'L', 'T', 'R', 'A', 'C', 'E', '\0'};

constexpr std::uint32_t tag(const char (&s)[5]) {
    return std::uint32_t(s[0]) | std::uint32_t(s[1]) << 8 | std::uint32_t(s[2]) << 16 |
           std::uint32_t(s[3]) << 24;
}

// FNV-1a over n bytes, continuing from h (the offset basis to start).
std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n,
                    std::uint64_t h = 1469598103934665603ull) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

// Calls f(tag, name, vector) for each section in file order.
template <class TraceT, class F>
void for_each_section(TraceT& t, F&& f) {
    f(tag("MATL"), "materials", t.materials);
    f(tag("LGHT"), "lights", t.lights);
    f(tag("OBJS"), "objects", t.objects);
    f(tag("NORM"), "normals", t.normals);
    f(tag("CONT"), "contributions", t.contributions);
    f(tag("VERT"), "vertices", t.vertices);
    f(tag("LITE"), "lightings", t.lightings);
    f(tag("LTRM"), "light_terms", t.light_terms);
    f(tag("TRIS"), "triangles", t.triangles);
    f(tag("SCAN"), "scanlines", t.scanlines);
    f(tag("PIXL"), "pixels", t.pixels);
    f(tag("COMP"), "composites", t.composites);
}
constexpr std::uint32_t kSectionCount = 13;  // HEAD + the twelve above

// The file as pieces to write in order: small header parts copied into `head` (kept in a
// deque, so their addresses stay put), the records as views of the trace's own vectors.
// The checksum runs over the pieces as they are added; nothing as large as a section is
// ever copied, so writing a trace takes no memory beyond it.
class Writer {
public:
    void bytes(const void* p, std::size_t n) {
        hash = fnv1a(static_cast<const std::uint8_t*>(p), n, hash);
        pieces.emplace_back(static_cast<const char*>(p), n);
    }
    template <class T>
    void value(const T& v) {
        std::string& copy = head.emplace_back(reinterpret_cast<const char*>(&v), sizeof v);
        bytes(copy.data(), copy.size());
    }
    template <class T>
    void section(std::uint32_t t, const T* records, std::uint64_t count) {
        value(t);
        value(std::uint32_t(sizeof(T)));
        value(count);
        if (count) bytes(records, std::size_t(count) * sizeof(T));
    }
    std::uint64_t hash = fnv1a(nullptr, 0);  // FNV-1a of everything so far
    std::vector<std::string_view> pieces;
    std::deque<std::string> head;
};

class Reader {
public:
    Reader(const std::uint8_t* d, std::size_t n, std::size_t whole, const std::string& l)
        : data(d), size(n), file_size(whole), label(l) {}

    void bytes(void* out, std::size_t n, const char* what) {
        if (pos > size || n > size - pos)
            throw InputError(ErrorCode::Truncated, label,
                             std::string("ends inside ") + what + " (at byte " +
                                 std::to_string(pos) + " of " + std::to_string(file_size) +
                                 ", needs " + std::to_string(n) + " more)");
        if (n == 0) return;  // an empty section's data() may be null: memcpy must not see it
        std::memcpy(out, data + pos, n);
        pos += n;
    }
    template <class T>
    T value(const char* what) {
        T v;
        bytes(&v, sizeof v, what);
        return v;
    }
    template <class T>
    void section(std::uint32_t want_tag, const char* name, std::vector<T>& out) {
        const auto t = value<std::uint32_t>(name);
        if (t != want_tag)
            throw InputError(ErrorCode::Corrupt, label,
                             std::string("expected section '") + name + "' at byte " +
                                 std::to_string(pos - 4) + ", found another tag");
        const auto record_size = value<std::uint32_t>(name);
        if (record_size != sizeof(T))
            throw InputError(ErrorCode::Corrupt, label,
                             std::string("section '") + name + "': records of " +
                                 std::to_string(record_size) + " bytes, expected " +
                                 std::to_string(sizeof(T)));
        const auto count = value<std::uint64_t>(name);
        if (count > (size - pos) / sizeof(T))
            throw InputError(ErrorCode::Truncated, label,
                             std::string("section '") + name + "' claims " + std::to_string(count) +
                                 " records but the file ends after " +
                                 std::to_string((size - pos) / sizeof(T)));
        out.resize(std::size_t(count));
        bytes(out.data(), out.size() * sizeof(T), name);
    }

    const std::uint8_t* data;
    std::size_t size;       // bytes this reader may read (the file less its checksum)
    std::size_t file_size;  // the whole file, for messages
    std::size_t pos = 0;
    const std::string& label;
};

}  // namespace

void write_trace(const std::filesystem::path& file, const Trace& trace) {
    Writer w;
    w.bytes(kMagic, sizeof kMagic);
    w.value(kTraceFormatVersion);
    w.value(kSectionCount);
    w.section(tag("HEAD"), &trace.header, 1);
    for_each_section(trace, [&](std::uint32_t t, const char*, const auto& v) {
        w.section(t, v.data(), v.size());
    });
    const std::uint64_t checksum = w.hash;
    w.value(checksum);
    // Through a temporary file and a rename: a failed write never truncates an older trace.
    write_output_file(file, w.pieces);
}

Trace parse_trace(const std::uint8_t* data, std::size_t size, const std::string& label) {
    Reader r(data, size, size, label);
    char magic[8];
    r.bytes(magic, sizeof magic, "the file signature");
    if (std::memcmp(magic, kMagic, sizeof magic) != 0)
        throw InputError(ErrorCode::ParseError, label,
                         "not a ShadeLab trace (the file does not start with \"SLTRACE\")");
    const auto version = r.value<std::uint32_t>("the version");
    if (version > kTraceFormatVersion)
        throw InputError(ErrorCode::UnsupportedVersion, label,
                         "version " + std::to_string(version) +
                             " is newer than this build reads (up to " +
                             std::to_string(kTraceFormatVersion) + ")");
    if (version < kTraceFormatVersion)
        throw InputError(ErrorCode::UnsupportedVersion, label,
                         "version " + std::to_string(version) +
                             " is older than this build reads (" +
                             std::to_string(kTraceFormatVersion) +
                             "): render the scene again to make a new trace");
    // The checksum covers everything before it: test it before trusting any count. The file
    // must hold the section count (4 bytes) and the checksum after the version: one of 20..23
    // bytes used to start the section walk past the end of what it may read.
    if (size < r.pos + 4 + 8)
        throw InputError(ErrorCode::Truncated, label, "ends before its checksum");
    std::uint64_t stored;
    std::memcpy(&stored, data + size - 8, 8);
    const std::uint64_t computed = fnv1a(data, size - 8);
    const auto sections = r.value<std::uint32_t>("the section count");
    if (sections != kSectionCount)
        throw InputError(
            ErrorCode::Corrupt, label,
            std::to_string(sections) + " sections, expected " + std::to_string(kSectionCount));
    Trace t;
    std::vector<TraceHeader> header;
    Reader body(data, size - 8, size, label);
    body.pos = r.pos;
    body.section(tag("HEAD"), "header", header);
    if (header.size() != 1)
        throw InputError(ErrorCode::Corrupt, label, "expected one header record");
    t.header = header[0];
    for_each_section(
        t, [&](std::uint32_t tg, const char* name, auto& v) { body.section(tg, name, v); });
    if (body.pos != size - 8)
        throw InputError(
            ErrorCode::Corrupt, label,
            std::to_string(size - 8 - body.pos) + " unexpected bytes after the last section");
    if (stored != computed)
        throw InputError(ErrorCode::Corrupt, label,
                         "checksum mismatch: the file was changed or damaged");
    validate_trace(t, label);
    return t;
}

Trace read_trace(const std::filesystem::path& file) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
        throw InputError(ErrorCode::MissingFile, file.string(),
                         "is a directory, expected a trace file (.sltrace)");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(ErrorCode::MissingFile, file.string(), "cannot be opened");
    std::vector<std::uint8_t> bytes;
    try {
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    } catch (const std::ios_base::failure&) {
        throw InputError(ErrorCode::MissingFile, file.string(), "cannot be read");
    }
    if (in.bad()) throw InputError(ErrorCode::MissingFile, file.string(), "cannot be read");
    return parse_trace(bytes.data(), bytes.size(), file.string());
}

}  // namespace shadelab::formats
