// libFuzzer target: binary traces through parse_trace (which ends with validate_trace).
// Each input is read twice: as it is, and with its last 8 bytes replaced by the right
// FNV-1a checksum, so that mutations reach the section walk and validate_trace instead of
// stopping at "checksum mismatch". A trace that passes is then handed to what reads traces
// after loading (the derivations, pixel lookup, the JSON export): validate_trace must
// reject anything those cannot follow.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <vector>

#include "fuzz_common.h"
#include "shadelab/derivation.h"
#include "shadelab/formats/trace_file.h"
#include "shadelab/trace.h"

namespace {

// The file's checksum: FNV-1a from the standard basis in version 4, from the basis with its
// last digit lost in versions 2 and 3 (docs/trace-format.md, "Checksum").
std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n) {
    std::uint32_t version = 0;
    std::memcpy(&version, p + 8, 4);
    std::uint64_t h = version >= 4 ? 14695981039346656037ull : 1469598103934665603ull;
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

void use(const shadelab::Trace& t) {
    using namespace shadelab;
    try {
        if (!t.pixels.empty()) {
            const auto last = std::uint32_t(t.pixels.size() - 1);
            (void)derive_pixel(t, 0);
            (void)derive_pixel(t, last);
            (void)to_string(t, last);
            (void)locate_pixel(t, last);
            const PixelIndex index = make_pixel_index(t);
            const PixelPlace at = locate_pixel(t, 0);
            (void)seek_pixel(t, index, at.x, at.y);
        }
        if (!t.scanlines.empty()) {
            (void)derive_scanline(t, 0);
            (void)derive_scanline(t, std::uint32_t(t.scanlines.size() - 1));
        }
        if (!t.vertices.empty()) {
            (void)derive_vertex(t, 0);
            (void)derive_vertex(t, std::uint32_t(t.vertices.size() - 1));
        }
        if (!t.lightings.empty() && !t.materials.empty()) (void)derive_lighting(t, 0, 0);
        std::ostringstream json;
        formats::export_trace_json(t, json, 1000);
    } catch (const InputError& e) {
        fuzz::check_error(e, /*names_input=*/false);
    }
}

void parse(const std::uint8_t* data, std::size_t size) {
    try {
        const shadelab::Trace t =
            shadelab::formats::parse_trace(data, size, shadelab::fuzz::kLabel);
        use(t);
    } catch (const shadelab::InputError& e) {
        shadelab::fuzz::check_error(e);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    parse(data, size);
    if (size >= 16) {
        std::vector<std::uint8_t> fixed(data, data + size);
        const std::uint64_t sum = fnv1a(fixed.data(), size - 8);
        if (std::memcmp(fixed.data() + size - 8, &sum, 8) != 0) {
            std::memcpy(fixed.data() + size - 8, &sum, 8);
            parse(fixed.data(), fixed.size());
        }
    }
    return 0;
}
