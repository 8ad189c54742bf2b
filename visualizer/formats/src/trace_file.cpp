// The binary trace format, version 4 (docs/trace-format.md, "Binary layout"). Little-endian:
//   "SLTRACE\0"  u32 version  u32 section count
//   per section: u32 tag  u32 record size  u64 record count  u32 encoding  u64 stored bytes,
//                then the stored bytes: the records as in memory (encoding 0), or one zstd
//                frame of the records byte-transposed in blocks (encoding 1)
//   u64 FNV-1a checksum of every byte before it (the stored bytes, as they are in the file)
// Sections come in a fixed order (HEAD MATL LGHT OBJS NORM CONT VERT LITE LTRM TRIS SCAN PIXL
// COMP; the record sections' list is trace_sections.h). Version 2 files (the same records, always
// stored as they are, and a 16-byte section header without encoding and stored bytes) are still
// read, and version 3 files (the same layout, checksummed from another offset basis).
#include "shadelab/formats/trace_file.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <deque>
#include <limits>
#include <memory>
#include <new>
#include <string_view>
#include <vector>

#include <zstd.h>

#include "shadelab/error.h"
#include "shadelab/formats/input_files.h"
#include "shadelab/formats/output_file.h"
#include "shadelab/formats/read_file.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_sections.h"

namespace shadelab::formats {

static_assert(std::endian::native == std::endian::little, "the trace format is little-endian");

namespace {

// The bytes of a file that are not records: the signature, version and count, the sections'
// headers and the checksum.
constexpr std::uint64_t kMaxTraceHeaderBytes = 16 + 32 * kTraceSectionCount + 8;

constexpr char kMagic[8] = {'S', 'L', 'T', 'R', 'A', 'C', 'E', '\0'};

// FNV-1a over n bytes, continuing from h (the offset basis to start). Versions 2 and 3 began
// from 1469598103934665603, the offset basis with its last decimal digit lost: they are still
// checked so; version 4 uses FNV-1a as it is defined (docs/trace-format.md, "Checksum").
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;  // 0xcbf29ce484222325
constexpr std::uint64_t kOldFnvOffsetBasis = 1469598103934665603ull;
constexpr std::uint64_t offset_basis(std::uint32_t version) {
    return version >= 4 ? kFnvOffsetBasis : kOldFnvOffsetBasis;
}
std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n, std::uint64_t h) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

// How a section's records are stored (version 3).
enum Encoding : std::uint32_t {
    kStoredAsIs = 0,  // count × size bytes, the records as in memory
    kZstdShuffled = 1,
};

// --- the byte transposition ---
// A section's records are cut into blocks of kBlockRecords(size) records (the last one may be
// shorter). Within a block of n records of `size` bytes, byte b of record i goes to position
// b · n + i: the block holds byte 0 of every record, then byte 1 of every record, and so on,
// so that the bytes of one field (the high bytes of a float, the zero high bytes of an index)
// lie side by side for the compressor. Lossless: unshuffle is its inverse.
constexpr std::size_t kBlockBytes = std::size_t(1) << 20;
constexpr std::size_t block_records(std::size_t size) {
    return kBlockBytes / size;  // every record is at most 92 bytes: never 0
}

void shuffle(const std::uint8_t* in, std::size_t n, std::size_t size, std::uint8_t* out) {
    for (std::size_t i = 0; i < n; ++i, in += size)
        for (std::size_t b = 0; b < size; ++b) out[b * n + i] = in[b];
}

void unshuffle(const std::uint8_t* in, std::size_t n, std::size_t size, std::uint8_t* out) {
    for (std::size_t i = 0; i < n; ++i, out += size)
        for (std::size_t b = 0; b < size; ++b) out[b] = in[b * n + i];
}

struct CCtxFree {
    void operator()(ZSTD_CCtx* c) const { ZSTD_freeCCtx(c); }
};
struct DCtxFree {
    void operator()(ZSTD_DCtx* c) const { ZSTD_freeDCtx(c); }
};

// The file as pieces to write in order: small header parts copied into `head`, the stored
// sections into `stored` (both deques, so their addresses stay put). The checksum runs over
// the pieces as they are added.
class Writer {
public:
    explicit Writer(const TraceWriteOptions& o) : options(o), hash(offset_basis(o.version)) {}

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
    void section(std::uint32_t t, const T* records, std::uint64_t count, bool may_compress) {
        const std::size_t raw = std::size_t(count) * sizeof(T);
        const auto* p = reinterpret_cast<const std::uint8_t*>(records);
        value(t);
        value(std::uint32_t(sizeof(T)));
        value(count);
        if (options.version == 2) {
            if (raw) bytes(records, raw);
            return;
        }
        if (raw && may_compress && options.level > 0) {
            std::string& z = stored.emplace_back();
            compress(p, std::size_t(count), sizeof(T), z);
            if (z.size() < raw) {
                value(std::uint32_t(kZstdShuffled));
                value(std::uint64_t(z.size()));
                bytes(z.data(), z.size());
                return;
            }
            stored.pop_back();  // no smaller: store the records as they are
        }
        value(std::uint32_t(kStoredAsIs));
        value(std::uint64_t(raw));
        if (raw) bytes(records, raw);
    }

    // One zstd frame (with its content size and checksum) of the records, block by block.
    void compress(const std::uint8_t* p, std::size_t count, std::size_t size, std::string& out) {
        if (!cctx) cctx.reset(ZSTD_createCCtx());
        if (!cctx) throw std::bad_alloc();
        ZSTD_CCtx_reset(cctx.get(), ZSTD_reset_session_only);
        ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_compressionLevel, options.level);
        ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_checksumFlag, 1);
        ZSTD_CCtx_setPledgedSrcSize(cctx.get(), count * size);
        const std::size_t per_block = block_records(size);
        block.resize(std::min(count, per_block) * size);
        const std::size_t chunk = ZSTD_CStreamOutSize();
        std::size_t used = 0;
        for (std::size_t first = 0; first < count; first += per_block) {
            const std::size_t n = std::min(per_block, count - first);
            shuffle(p + first * size, n, size, block.data());
            ZSTD_inBuffer in{block.data(), n * size, 0};
            const bool last = first + n == count;
            for (;;) {
                if (out.size() - used < chunk) out.resize(std::max(2 * out.size(), used + chunk));
                ZSTD_outBuffer o{out.data() + used, out.size() - used, 0};
                const std::size_t left =
                    ZSTD_compressStream2(cctx.get(), &o, &in, last ? ZSTD_e_end : ZSTD_e_continue);
                if (ZSTD_isError(left))
                    throw InputError(ErrorCode::LimitExceeded, "trace",
                                     std::string("cannot compress: ") + ZSTD_getErrorName(left));
                used += o.pos;
                if (last ? left == 0 : in.pos == in.size) break;
            }
        }
        out.resize(used);
        out.shrink_to_fit();
    }

    TraceWriteOptions options;
    std::uint64_t hash;  // FNV-1a of everything so far
    std::vector<std::string_view> pieces;
    std::deque<std::string> head, stored;
    std::unique_ptr<ZSTD_CCtx, CCtxFree> cctx;
    std::vector<std::uint8_t> block;
};

// The most records a section may hold, from the sections read before it, and the words that
// say why ("the scanlines' pixel counts allow").
struct SectionBound {
    std::uint64_t most = std::numeric_limits<std::uint64_t>::max();
    std::string why;
};

template <class Records, class F>
std::uint64_t sum_of(const Records& records, F&& f) {
    std::uint64_t n = 0;
    for (const auto& r : records) n += f(r);
    return n;
}

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
    return a > std::numeric_limits<std::uint64_t>::max() - b
               ? std::numeric_limits<std::uint64_t>::max()
               : a + b;
}
std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b) {
    return b != 0 && a > std::numeric_limits<std::uint64_t>::max() / b
               ? std::numeric_limits<std::uint64_t>::max()
               : a * b;
}

// The pixels one triangle record can own: one per column and row of the recorded region,
// clipped to the image.
std::uint64_t region_pixels(const TraceHeader& h) {
    auto span = [](std::int64_t lo, std::int64_t hi, std::int64_t side) -> std::uint64_t {
        lo = std::clamp<std::int64_t>(lo, 0, side);
        hi = std::clamp<std::int64_t>(hi, 0, side);
        return hi > lo ? std::uint64_t(hi - lo) : 0;
    };
    return span(h.region[0], h.region[2], h.width) * span(h.region[1], h.region[3], h.height);
}

// The lightings the objects can have been given (scanline.cpp): a Gouraud object's one per
// mesh vertex (its normals, one per mesh vertex, or its vertex records), a flat object's one
// per mesh face (the scene's at most kMaxSceneTriangles), a Phong object's one per lit pixel
// (each of its triangle records owns at most the region's pixels). Recording that runs out of
// room stops at once but for what the vectors' spare room still takes: at most as many again
// (they grow by doubling) and 16.
SectionBound lightings_bound(const Trace& t) {
    std::uint64_t most = 0;
    bool flat = false;
    for (const ObjectRecord& o : t.objects) {
        if (o.shading == std::uint32_t(ShadingMode::Gouraud))
            most = saturating_add(most, std::uint64_t(o.normal_count) + o.vertex_count);
        else if (o.shading == std::uint32_t(ShadingMode::Phong))
            most = saturating_add(most, saturating_mul(o.triangle_count, region_pixels(t.header)));
        else if (o.shading == std::uint32_t(ShadingMode::Flat))
            flat = true;
    }
    if (flat) most = saturating_add(most, kMaxSceneTriangles);
    if (t.header.truncated) most = saturating_add(saturating_mul(most, 2), 16);
    return {most,
            "the objects (a vertex each in Gouraud, a face each in flat, up to kMaxSceneTriangles, "
            "a pixel of the region per triangle in Phong) allow"};
}

// The sections whose size the ones before them fix (validate_trace checks the same once
// everything is read), checked before anything is allocated: the recorder writes each
// object's normals, vertices and triangles in one run between its begin and its end, so the
// objects' counts sum to those sections' sizes; each normal's m contributions follow the
// previous normal's; the lights are the header's light count, the light terms light_count per
// lighting, the pixels the sum of the scanlines' pixel counts, at most one composite per
// pixel; and each scanline counts in its triangle's scanline_count (the recorder counts every
// one). A section none of these bound (the materials, the objects) is bounded by
// kMaxTraceReadBytes, and every one by the 32-bit indices that name its records.
SectionBound bound_of(const Trace& t, std::string_view name) {
    auto is = [&](const char* n) { return name == n; };
    if (is("lights")) return {t.header.light_count, "the header's light count allows"};
    if (is("normals"))
        return {sum_of(t.objects, [](const ObjectRecord& o) { return o.normal_count; }),
                "the objects' normal counts allow"};
    if (is("contributions"))
        return {sum_of(t.normals, [](const NormalRecord& n) { return n.m; }),
                "the normals' contribution counts (m) allow"};
    if (is("vertices"))
        return {sum_of(t.objects, [](const ObjectRecord& o) { return o.vertex_count; }),
                "the objects' vertex counts allow"};
    if (is("lightings")) return lightings_bound(t);
    if (is("light_terms"))
        return {std::uint64_t(t.lightings.size()) * t.header.light_count,
                "the lightings × the header's light count allow"};
    if (is("triangles"))
        return {sum_of(t.objects, [](const ObjectRecord& o) { return o.triangle_count; }),
                "the objects' triangle counts allow"};
    if (is("scanlines"))
        return {sum_of(t.triangles, [](const TriangleRecord& r) { return r.scanline_count; }),
                "the triangles' scanline counts allow"};
    if (is("pixels"))
        return {sum_of(t.scanlines, [](const ScanlineRecord& s) { return s.pixel_count; }),
                "the scanlines' pixel counts allow"};
    if (is("composites")) return {t.pixels.size(), "one per pixel record allows"};
    return {};
}

// "section 'pixels' (at byte 1234)": where a section's tag starts.
std::string located(const char* name, std::size_t at) {
    return std::string("section '") + name + "' (at byte " + std::to_string(at) + ")";
}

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
    template <class T, class A>
    void section(std::uint32_t want_tag, const char* name, std::vector<T, A>& out) {
        const std::size_t at = pos;
        const auto t = value<std::uint32_t>(name);
        if (t != want_tag)
            throw InputError(ErrorCode::Corrupt, label,
                             std::string("expected section '") + name + "' at byte " +
                                 std::to_string(at) + ", found another tag");
        const auto record_size = value<std::uint32_t>(name);
        if (record_size != sizeof(T))
            throw InputError(ErrorCode::Corrupt, label,
                             std::string("section '") + name + "': records of " +
                                 std::to_string(record_size) + " bytes, expected " +
                                 std::to_string(sizeof(T)));
        const auto count = value<std::uint64_t>(name);
        std::uint32_t encoding = kStoredAsIs;
        std::uint64_t stored = 0;
        if (version >= 3) {
            encoding = value<std::uint32_t>(name);
            stored = value<std::uint64_t>(name);
            if (encoding != kStoredAsIs && encoding != kZstdShuffled)
                throw InputError(ErrorCode::Corrupt, label,
                                 located(name, at) + ": unknown encoding " +
                                     std::to_string(encoding) + " (0 as is, 1 zstd)");
        }
        if (encoding == kStoredAsIs) {
            if (count > (size - pos) / sizeof(T))
                throw InputError(ErrorCode::Truncated, label,
                                 std::string("section '") + name + "' claims " +
                                     std::to_string(count) + " records but the file ends after " +
                                     std::to_string((size - pos) / sizeof(T)));
            if (version >= 3 && stored != count * sizeof(T))
                throw InputError(ErrorCode::Corrupt, label,
                                 located(name, at) + ": " + std::to_string(stored) +
                                     " stored bytes for " + std::to_string(count) + " records of " +
                                     std::to_string(sizeof(T)) + " bytes stored as they are");
            reserve(name, at, count * sizeof(T));
            check_bound(name, at, count);
            note_stored(count * sizeof(T));
            try {
                out.resize(std::size_t(count));
            } catch (const std::bad_alloc&) {
                throw out_of_memory(name, at, count * sizeof(T));
            }
            bytes(out.data(), out.size() * sizeof(T), name);
            return;
        }
        if (stored > size - pos)
            throw InputError(ErrorCode::Truncated, label,
                             located(name, at) + " claims " + std::to_string(stored) +
                                 " stored bytes but the file ends after " +
                                 std::to_string(size - pos));
        // Records are named by u32 indices (kNone is no record): a section cannot hold more.
        if (count >= kNone)
            throw InputError(ErrorCode::Corrupt, label,
                             located(name, at) + ": " + std::to_string(count) +
                                 " records; indices are 32-bit, so at most " +
                                 std::to_string(kNone - 1ull));
        const std::uint64_t raw = count * sizeof(T);
        const std::uint8_t* frame = data + pos;
        const unsigned long long declared = ZSTD_getFrameContentSize(frame, std::size_t(stored));
        if (declared == ZSTD_CONTENTSIZE_ERROR)
            throw InputError(ErrorCode::Corrupt, label,
                             located(name, at) + ": the stored bytes are not a zstd frame");
        if (declared == ZSTD_CONTENTSIZE_UNKNOWN)
            throw InputError(ErrorCode::Corrupt, label,
                             located(name, at) + ": the zstd frame does not declare its size");
        if (declared != raw)
            throw InputError(ErrorCode::Corrupt, label,
                             located(name, at) + ": the zstd frame declares " +
                                 std::to_string(declared) + " bytes, expected " +
                                 std::to_string(count) + " records × " + std::to_string(sizeof(T)) +
                                 " = " + std::to_string(raw));
        // A zstd block takes at least 4 bytes (3 of header, 1 of an RLE byte) and gives at most
        // 128 KiB: a frame of `stored` bytes cannot hold more than 32768 × stored.
        if (raw / kMaxZstdRatio > stored)
            throw InputError(ErrorCode::Corrupt, label,
                             located(name, at) + ": the zstd frame declares " +
                                 std::to_string(raw) + " bytes, more than its " +
                                 std::to_string(stored) + " stored bytes can hold (at most " +
                                 std::to_string(stored * kMaxZstdRatio) + ")");
        reserve(name, at, raw);
        if (raw > kUncheckedUnpackBytes) verify_checksum();  // a damaged file is said so first
        check_bound(name, at, count);
        note_stored(stored);
        try {
            decompress(name, at, frame, std::size_t(stored), std::size_t(count), out);
        } catch (const std::bad_alloc&) {
            throw out_of_memory(name, at, raw);
        }
        pos += std::size_t(stored);
    }

    // What the sections before this one say it can hold, checked before anything is allocated
    // or unpacked: a few kilobytes of zstd cannot claim gigabytes of pixels no scanline owns.
    void check_bound(const char* name, std::size_t at, std::uint64_t count) const {
        if (count > bound.most)
            throw InputError(ErrorCode::Corrupt, label,
                             located(name, at) + ": " + std::to_string(count) + " records, but " +
                                 bound.why + " at most " + std::to_string(bound.most));
    }

    // The records of a section that do not fit in this machine's memory: a located refusal,
    // never "internal error: std::bad_alloc".
    InputError out_of_memory(const char* name, std::size_t at, std::uint64_t raw) const {
        return InputError(ErrorCode::LimitExceeded, label,
                          located(name, at) + ": its records take " + std::to_string(raw) +
                              " bytes in memory, more than this machine has free");
    }

    void note_stored(std::uint64_t n) {
        if (info && sections_read < info->stored.size()) info->stored[sections_read] = n;
        ++sections_read;
    }

    // Counts a section against kMaxTraceReadBytes before anything is allocated for it.
    void reserve(const char* name, std::size_t at, std::uint64_t raw) {
        total += raw;
        if (total > kMaxTraceReadBytes)
            throw InputError(ErrorCode::LimitExceeded, label,
                             located(name, at) + ": the records reach " + std::to_string(total) +
                                 " bytes in memory, more than a trace may hold (" +
                                 std::to_string(kMaxTraceReadBytes) +
                                 ", kMaxTraceReadBytes in shadelab/formats/trace_file.h)");
    }

    // Decompresses one frame into `out`, block by block: the vector's memory is reserved once
    // and filled only as far as the frame really goes, so a frame that stops short never costs
    // the memory it declared.
    template <class T, class A>
    void decompress(const char* name, std::size_t at, const std::uint8_t* frame, std::size_t stored,
                    std::size_t count, std::vector<T, A>& out) {
        if (std::uint64_t(count) * sizeof(T) > kUncheckedUnpackBytes) verify_checksum();
        if (!dctx) {
            dctx.reset(ZSTD_createDCtx());
            if (!dctx) throw std::bad_alloc();
            // The writer's levels (1..19) use windows of at most 8 MiB; refuse larger ones
            // rather than let a frame ask for up to 2 GiB of window.
            ZSTD_DCtx_setParameter(dctx.get(), ZSTD_d_windowLogMax, 24);
        }
        ZSTD_DCtx_reset(dctx.get(), ZSTD_reset_session_only);
        // zstd buffers what it reads, so the place of a finding is the section's (its tag).
        auto damaged = [&](const std::string& why) {
            return InputError(
                ErrorCode::Corrupt, label,
                located(name, at) + ": the compressed records are damaged (" + why + ")");
        };
        const std::size_t per_block = block_records(sizeof(T));
        block.resize(std::min(count, per_block) * sizeof(T));
        out.clear();
        out.reserve(count);
        ZSTD_inBuffer in{frame, stored, 0};
        std::size_t left = 1;  // what ZSTD_decompressStream last asked for; 0: the frame ended
        for (std::size_t first = 0; first < count; first += per_block) {
            const std::size_t n = std::min(per_block, count - first);
            ZSTD_outBuffer o{block.data(), n * sizeof(T), 0};
            while (o.pos < o.size) {
                if (left == 0 || in.pos == in.size)
                    throw InputError(ErrorCode::Truncated, label,
                                     located(name, at) + ": the compressed records end after " +
                                         std::to_string(first * sizeof(T) + o.pos) + " of " +
                                         std::to_string(count * sizeof(T)) + " bytes");
                const std::size_t before_in = in.pos, before_out = o.pos;
                left = ZSTD_decompressStream(dctx.get(), &o, &in);
                if (ZSTD_isError(left)) throw damaged(ZSTD_getErrorName(left));
                if (in.pos == before_in && o.pos == before_out && left != 0)
                    throw damaged("no progress");
            }
            out.resize(first + n);
            unshuffle(block.data(), n, sizeof(T),
                      reinterpret_cast<std::uint8_t*>(out.data() + first));
        }
        // The frame's end: its checksum, which zstd compares with what it gave.
        while (left != 0) {
            if (in.pos == in.size)
                throw InputError(ErrorCode::Truncated, label,
                                 located(name, at) +
                                     ": the compressed records end before their frame's checksum");
            std::uint8_t spare = 0;  // anything written here is past the declared size
            ZSTD_outBuffer o{&spare, 1, 0};
            const std::size_t before_in = in.pos;
            left = ZSTD_decompressStream(dctx.get(), &o, &in);
            if (ZSTD_isError(left)) throw damaged(ZSTD_getErrorName(left));
            if (o.pos != 0) throw damaged("more bytes than the frame declares");
            if (in.pos == before_in && left != 0) throw damaged("no progress");
        }
        if (in.pos != in.size)
            throw InputError(ErrorCode::Corrupt, label,
                             located(name, at) + ": " + std::to_string(in.size - in.pos) +
                                 " stored bytes after the zstd frame");
    }

    // A large frame is unpacked only from a file whose checksum holds (it covers the stored
    // bytes, so it costs no unpacking): a damaged file of a few hundred kilobytes could
    // otherwise declare gigabytes of records and have them filled before the mismatch was
    // seen. Smaller frames are unpacked first, so a damaged or cut file names its section.
    static constexpr std::uint64_t kUncheckedUnpackBytes = std::uint64_t(64) << 20;
    void verify_checksum() {
        if (checksum_verified || size + 8 > file_size) return;  // (the body's reader only)
        std::uint64_t stored_checksum;
        std::memcpy(&stored_checksum, data + size, 8);
        if (stored_checksum != fnv1a(data, size, offset_basis(version)))
            throw InputError(ErrorCode::Corrupt, label,
                             "checksum mismatch: the file was changed or damaged");
        checksum_verified = true;
    }

    static constexpr std::uint64_t kMaxZstdRatio = 32768;

    const std::uint8_t* data;
    std::size_t size;       // bytes this reader may read (the file less its checksum)
    std::size_t file_size;  // the whole file, for messages
    std::size_t pos = 0;
    const std::string& label;
    SectionBound bound;  // the next section's
    std::uint32_t version = kTraceFormatVersion;
    std::uint64_t total = 0;  // the records' bytes in memory so far
    TraceFileInfo* info = nullptr;
    std::size_t sections_read = 0;
    bool checksum_verified = false;
    std::unique_ptr<ZSTD_DCtx, DCtxFree> dctx;
    std::vector<std::uint8_t> block;
};

}  // namespace

std::uint64_t write_trace(const std::filesystem::path& file, const Trace& trace,
                          const TraceWriteOptions& options) {
    if (options.version < kOldestTraceFormatVersion || options.version > kTraceFormatVersion)
        throw InputError(ErrorCode::BadArgument, file.string(),
                         "trace format version " + std::to_string(options.version) +
                             " cannot be written (2, 3 or 4)");
    if (options.level < 0 || options.level > kMaxTraceCompressionLevel)
        throw InputError(ErrorCode::BadArgument, file.string(),
                         "compression level " + std::to_string(options.level) + " is not 0.." +
                             std::to_string(kMaxTraceCompressionLevel));
    Writer w(options);
    w.bytes(kMagic, sizeof kMagic);
    w.value(options.version);
    w.value(kTraceSectionCount);
    // The header stays as it is, at a fixed place (byte 16), for tools that only look at it.
    w.section(trace_section_tag("HEAD"), &trace.header, 1, false);
    for_each_section(trace, [&](std::uint32_t t, const char*, const auto& v) {
        w.section(t, v.data(), v.size(), true);
    });
    const std::uint64_t checksum = w.hash;
    w.value(checksum);
    std::uint64_t total = 0;
    for (std::string_view p : w.pieces) total += p.size();
    // Through a temporary file and a rename: a failed write never truncates an older trace.
    write_output_file(file, w.pieces);
    return total;
}

Trace parse_trace(const std::uint8_t* data, std::size_t size, const std::string& label,
                  TraceFileInfo* info) {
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
    if (version < kOldestTraceFormatVersion)
        throw InputError(ErrorCode::UnsupportedVersion, label,
                         "version " + std::to_string(version) +
                             " is older than this build reads (" +
                             std::to_string(kOldestTraceFormatVersion) + " to " +
                             std::to_string(kTraceFormatVersion) +
                             "): render the scene again to make a new trace");
    // The checksum covers everything before it. The file must hold the section count (4
    // bytes) and the checksum after the version: one of 20..23 bytes used to start the section
    // walk past the end of what it may read.
    if (size < r.pos + 4 + 8)
        throw InputError(ErrorCode::Truncated, label, "ends before its checksum");
    std::uint64_t checksum;
    std::memcpy(&checksum, data + size - 8, 8);
    const auto sections = r.value<std::uint32_t>("the section count");
    if (sections != kTraceSectionCount)
        throw InputError(
            ErrorCode::Corrupt, label,
            std::to_string(sections) + " sections, expected " + std::to_string(kTraceSectionCount));
    Trace t;
    std::vector<TraceHeader> header;
    Reader body(data, size - 8, size, label);
    body.pos = r.pos;
    body.version = version;
    TraceFileInfo found;
    found.version = version;
    found.file_bytes = size;
    body.info = &found;
    body.section(trace_section_tag("HEAD"), "header", header);
    if (header.size() != 1)
        throw InputError(ErrorCode::Corrupt, label, "expected one header record");
    t.header = header[0];
    for_each_section(t, [&](std::uint32_t tg, const char* name, auto& v) {
        body.bound = bound_of(t, name);
        body.section(tg, name, v);
    });
    if (body.pos != size - 8)
        throw InputError(
            ErrorCode::Corrupt, label,
            std::to_string(size - 8 - body.pos) + " unexpected bytes after the last section");
    if (checksum != fnv1a(data, size - 8, offset_basis(version)))
        throw InputError(ErrorCode::Corrupt, label,
                         "checksum mismatch: the file was changed or damaged");
    validate_trace(t, label);
    if (info) *info = found;
    return t;
}

Trace read_trace(const std::filesystem::path& file, TraceFileInfo* info) {
    // A trace holds at most kMaxTraceReadBytes of records, stored as they are at worst, and
    // its headers: a file larger than that is no trace this build reads.
    const std::string bytes =
        read_whole_file(file, file.string(),
                        {"trace", kMaxTraceReadBytes + kMaxTraceHeaderBytes,
                         "kMaxTraceReadBytes in shadelab/formats/trace_file.h"});
    return parse_trace(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(),
                       file.string(), info);
}

}  // namespace shadelab::formats
