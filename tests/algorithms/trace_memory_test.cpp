// The trace budget (TraceOptions::max_bytes, `--trace-max-mb`) bounds the memory a traced
// render adds, not only the records' bytes: the vectors' spare capacity and a reallocation's
// old and new buffers are inside it. Measured here with a counting operator new: every heap
// allocation of this test executable goes through it, and while a render runs the counter
// keeps the peak of the bytes live since the render began.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

#include <malloc.h>

#include "scenes.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<std::int64_t> g_live{0}, g_peak{0};

void count(void* p, bool allocated) {
    if (!p || !g_counting.load(std::memory_order_relaxed)) return;
    const auto n = std::int64_t(malloc_usable_size(p));
    if (!allocated) {
        g_live.fetch_sub(n, std::memory_order_relaxed);
        return;
    }
    const std::int64_t live = g_live.fetch_add(n, std::memory_order_relaxed) + n;
    std::int64_t peak = g_peak.load(std::memory_order_relaxed);
    while (live > peak && !g_peak.compare_exchange_weak(peak, live)) {
    }
}

void* allocate(std::size_t n) {
    void* p = std::malloc(n ? n : 1);
    if (!p) throw std::bad_alloc();
    count(p, true);
    return p;
}
void release(void* p) {
    count(p, false);
    std::free(p);
}

// The peak of the bytes allocated, above what was live before, while f runs.
template <class F>
std::int64_t peak_while(F&& f) {
    g_live = 0;
    g_peak = 0;
    g_counting = true;
    f();
    g_counting = false;
    return g_peak.load();
}

bool same_bytes(const shadelab::Image& a, const shadelab::Image& b) {
    return a.color.size() == b.color.size() &&
           std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(a.color[0])) == 0;
}

}  // namespace

// Replacing the global allocation functions is allowed ([replacement.functions]). Every
// plain form is replaced, the nothrow ones too, so whatever the library allocates is freed
// by the same pair (an address sanitizer checks that new and delete match); the aligned forms
// are left to the library, whose new and delete match each other.
void* operator new(std::size_t n) {
    return allocate(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    void* p = std::malloc(n ? n : 1);
    count(p, true);
    return p;
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    void* p = std::malloc(n ? n : 1);
    count(p, true);
    return p;
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    release(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    release(p);
}
void* operator new[](std::size_t n) {
    return allocate(n);
}
void operator delete(void* p) noexcept {
    release(p);
}
void operator delete[](void* p) noexcept {
    release(p);
}
void operator delete(void* p, std::size_t) noexcept {
    release(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    release(p);
}

TEST_CASE("The trace budget bounds what a traced render adds, reallocations included",
          "[trace][memory]") {
    using namespace shadelab;
    // Every branch: two lights (one with shadows), glass over a floor (composites), spheres.
    const Scene scene = test::every_branch_scene();
    for (const ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
        RenderOptions o;
        o.shading = mode;
        o.width = 640;
        o.height = 480;
        o.threads = 1;  // the traced render runs on one thread: compare like with like
        Image plain;
        const std::int64_t untraced = peak_while([&] { render(scene, o, plain); });
        Trace whole;
        {
            TraceRecorder all(whole);
            Image image;
            render(scene, o, image, all);
        }
        for (const std::uint64_t budget : {1'000'000ull, 3'000'000ull, 6'000'000ull}) {
            INFO("mode " << to_string(mode) << ", budget " << budget << " bytes, whole trace "
                         << whole.byte_size());
            REQUIRE(whole.byte_size() > budget);  // every budget cuts the trace
            Trace trace;
            TraceOptions to;
            to.max_bytes = budget;
            TraceRecorder recorder(trace, to);
            Image image;
            const std::int64_t traced = peak_while([&] { render(scene, o, image, recorder); });
            // What the traced render adds at its peak: at most the budget, and a little for
            // the allocator's rounding of the vectors' blocks (malloc_usable_size counts the
            // whole block: up to a page each for the 13 vectors) and the traced path's own
            // scratch (a few hundred bytes).
            CHECK(traced - untraced <= std::int64_t(budget) + 64 * 1024);
            CHECK(recorder.capacity_bytes() <= budget);
            CHECK(trace.header.truncated == 1);
            // The budget is used: a reallocation needs the old buffer and the new one, so
            // the records reach at least a third of it.
            CHECK(trace.byte_size() * 3 >= budget);
            CHECK_NOTHROW(validate_trace(trace, "cut"));
            CHECK(same_bytes(plain, image));
        }
    }
}
