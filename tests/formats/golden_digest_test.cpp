// Golden digests: every shipped scene in every shading mode renders to the same image bytes
// and records the same trace bytes as when the digests were taken (before the rasterizer was
// split into its files). A change of arithmetic, of record order or of a record's fields
// shows here as a changed digest. Refresh only for an intended change of output:
//     SHADELAB_PRINT_DIGESTS=1 tests_formats "[golden]"   (prints the table below)
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "shadelab/formats/scene_file.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

namespace {

const std::filesystem::path kRoot(SHADELAB_SOURCE_DIR);

// FNV-1a, 64 bits, over raw bytes.
struct Digest {
    std::uint64_t h = 1469598103934665603ull;
    void add(const void* data, std::size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
    }
    template <class T, class A>
    void add(const std::vector<T, A>& v) {
        const std::uint64_t n = v.size();
        add(&n, sizeof n);
        if (!v.empty()) add(v.data(), v.size() * sizeof(T));
    }
};

std::uint64_t image_digest(const shadelab::Image& image) {
    Digest d;
    d.add(image.color);
    d.add(image.depth);
    return d.h;
}

std::uint64_t trace_digest(const shadelab::Trace& t) {
    Digest d;
    d.add(&t.header, sizeof t.header);
    d.add(t.materials);
    d.add(t.lights);
    d.add(t.objects);
    d.add(t.normals);
    d.add(t.contributions);
    d.add(t.vertices);
    d.add(t.lightings);
    d.add(t.light_terms);
    d.add(t.triangles);
    d.add(t.scanlines);
    d.add(t.pixels);
    d.add(t.composites);
    return d.h;
}

struct Golden {
    const char* scene;
    shadelab::ShadingMode mode;
    std::uint64_t image, trace;
};

// Taken with the single-file rasterizer of trace format 2 (commit 4d2343d); the split into
// files left every digest as it was. The trace digests of the scenes with hidden pixels
// (Gouraud and Phong of all but the single triangle) changed once since, on purpose: a
// hidden pixel's record now holds a defined I_p (Gouraud: its interpolation; Phong: 0)
// instead of the scanline's I_a or N_a. The image digests changed once, on purpose, for the
// one scene that casts shadows (four_spheres): the shadow maps are fitted to the view and
// the self-shadowing margin is a normal offset and a bias in texels instead of 1 % of the
// depth, which clears the acne along the spheres' terminators (docs/rendering.md, Shadows).
constexpr auto Flat = shadelab::ShadingMode::Flat;
constexpr auto Gouraud = shadelab::ShadingMode::Gouraud;
constexpr auto Phong = shadelab::ShadingMode::Phong;
const Golden kGolden[] = {
    {"single_triangle", Flat, 0x43e372c7e3d7b573ull, 0x365843670ad57396ull},
    {"single_triangle", Gouraud, 0x952e2ed037ac3438ull, 0x2b8ac51e0feb54acull},
    {"single_triangle", Phong, 0x26791e7e673ac935ull, 0x0d73d0d1c4978631ull},
    {"coarse_sphere", Flat, 0x9f2d6976e26cf934ull, 0x98754a9c1de4ce5cull},
    {"coarse_sphere", Gouraud, 0x3062af6183b6f47aull, 0xddab334bf8d21c6bull},
    {"coarse_sphere", Phong, 0x252f10144cdee5ffull, 0xe4ebc792634ba162ull},
    {"four_spheres", Flat, 0x7cfb6245adb7cdeaull, 0x43225c05299aec0cull},
    {"four_spheres", Gouraud, 0x76b320f2c4c92210ull, 0x473ce8e4f49100dcull},
    {"four_spheres", Phong, 0x96dbf6e49fbf0e78ull, 0x2cfd404b2df57a3dull},
    {"african_head", Flat, 0x779869224f54da27ull, 0x37d0ab6867a575b4ull},
    {"african_head", Gouraud, 0xe9109931ccd1d0d8ull, 0x19e25d52ac5e0b02ull},
    {"african_head", Phong, 0x1e9c1162bccaeccbull, 0xb866d0480baa1588ull},
};

}  // namespace

TEST_CASE("Every shipped scene and mode renders and traces the bytes of the golden digests",
          "[formats][golden]") {
    const char* scenes[] = {"single_triangle", "coarse_sphere", "four_spheres", "african_head"};
    const shadelab::ShadingMode modes[] = {
        shadelab::ShadingMode::Flat, shadelab::ShadingMode::Gouraud, shadelab::ShadingMode::Phong};
    const bool print = std::getenv("SHADELAB_PRINT_DIGESTS") != nullptr;
    for (const char* name : scenes) {
        const shadelab::Scene scene =
            shadelab::load_scene(kRoot / "lessons/scenes" / (std::string(name) + ".json"));
        for (shadelab::ShadingMode mode : modes) {
            shadelab::RenderOptions options;
            options.shading = mode;
            shadelab::Image plain, traced;
            shadelab::render(scene, options, plain);
            shadelab::Trace trace;
            shadelab::TraceRecorder recorder(trace);
            shadelab::render(scene, options, traced, recorder);
            const std::uint64_t image = image_digest(plain), trace_h = trace_digest(trace);
            if (print) {
                const char* names[] = {"Flat", "Gouraud", "Phong"};
                std::printf("    {\"%s\", %s, 0x%016llxull, 0x%016llxull},\n", name,
                            names[int(mode)], (unsigned long long)image,
                            (unsigned long long)trace_h);
                continue;
            }
            INFO(name << " " << shadelab::to_string(mode));
            // The traced render writes the untraced image, bit for bit.
            CHECK(image_digest(traced) == image);
            bool found = false;
            for (const Golden& g : kGolden) {
                if (std::string(g.scene) != name || g.mode != mode) continue;
                found = true;
                CHECK(image == g.image);
                CHECK(trace_h == g.trace);
            }
            CHECK(found);
        }
    }
}
