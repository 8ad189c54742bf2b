// Phong shading's opaque pixels, lit kLanes (32) at a time with one array per component so
// the compiler can use SIMD lanes (this file is built with -O3). Every lane runs the steps of
// evaluate_local_model (lighting.cpp) in the same order, calling the same formulas
// (lighting.h: lambert_*, whole_power, specular_gate, phong_specular, schlick_*), so
// each pixel gets the bits the plain function would give it; the test "Phong lanes record
// what evaluate_local_model computes" holds the two to that, term by term. Traced, each
// recorded lane's terms go straight into its LightingRecord and LightTermRecords.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "internal.h"

namespace shadelab::detail {

namespace {

// kLanes floats that multiply lane by lane: cos^n α by whole_power for all lanes at once.
struct LaneFloats {
    float v[kLanes];
    LaneFloats() = default;  // uninitialised, as the lanes' other arrays
    explicit LaneFloats(float x) {
        for (int k = 0; k < kLanes; ++k) v[k] = x;
    }
    float& operator[](int k) { return v[k]; }
    float operator[](int k) const { return v[k]; }
    LaneFloats& operator*=(const LaneFloats& o) {
        for (int k = 0; k < kLanes; ++k) v[k] *= o.v[k];
        return *this;
    }
};

}  // namespace

// On x86-64 the lanes are also compiled for AVX2 (8 floats to an operation instead of 4), and
// the program picks that version where the processor has it. The same operations in the same
// order, without fused multiply-adds: the same bits either way. Not under the address
// sanitizer, whose build (in CI) thus runs the other version against the same golden digests.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
#define SHADELAB_LANES [[gnu::target_clones("avx2", "default")]]
#else
#define SHADELAB_LANES
#endif

template <class Sink>
SHADELAB_LANES void light_phong_batch(Context& ctx, Sink& sink, const Material& m) {
    PhongBatch& b = ctx.phong;
    const int n = b.count;
    for (int k = n; k < kLanes; ++k) {  // idle lanes repeat lane 0 (never written back)
        b.Nx[k] = b.Nx[0], b.Ny[k] = b.Ny[0], b.Nz[k] = b.Nz[0];
        b.Px[k] = b.Px[0], b.Py[k] = b.Py[0], b.Pz[k] = b.Pz[0];
    }
    // V: towards the viewer, at each pixel's surface point (orthographic: one direction).
    float Vx[kLanes], Vy[kLanes], Vz[kLanes];
    for (int k = 0; k < kLanes; ++k) {
        glm::vec3 V = -ctx.frame.forward;
        if (!ctx.frame.orthographic)
            V = glm::normalize(ctx.frame.eye - glm::vec3(b.Px[k], b.Py[k], b.Pz[k]));
        Vx[k] = V.x, Vy[k] = V.y, Vz[k] = V.z;
    }
    // Per light and lane: L, the shadow test, cos θ, cos α and the power of cos α.
    const std::size_t light_count = ctx.scene.lights.size();
    struct Lanes {  // no initialisers: filled lane by lane, for the lights there are
        float Lx[kLanes], Ly[kLanes], Lz[kLanes];
        std::int32_t shadow[kLanes];  // 0 or 1 (as wide as a float: one SIMD choice)
        ShadowResult result[kLanes];  // the shadow test as the trace records it
        float depth[kLanes], occluder[kLanes];
        float cos_theta[kLanes];
        LaneFloats cos_alpha, power;
    };
    std::array<Lanes, kMaxLights> lanes;
    float Ld[3][kLanes] = {}, Lr[3][kLanes] = {};
    const bool whole_n = is_whole_exponent(m.n);
    const bool schlick = m.specular == SpecularModel::Schlick;
    for (std::size_t i = 0; i < light_count; ++i) {
        const Light& light = ctx.scene.lights[i];
        const glm::vec3 L_p = light.L_p;
        Lanes& l = lanes[i];
        for (int k = 0; k < kLanes; ++k) {
            glm::vec3 L = ctx.directional_L[i];
            if (light.type != LightType::Directional)
                L = towards_point_light(light.position, {b.Px[k], b.Py[k], b.Pz[k]},
                                        {b.Nx[k], b.Ny[k], b.Nz[k]});
            l.Lx[k] = L.x, l.Ly[k] = L.y, l.Lz[k] = L.z;
            l.shadow[k] = false;
            if constexpr (Sink::enabled) {
                l.result[k] = ShadowResult::NotTested;
                l.depth[k] = l.occluder[k] = 0.0f;
            }
        }
        if (ctx.shadow_maps[i].active) {
            for (int k = 0; k < n; ++k) {
                const glm::vec3 N(b.Nx[k], b.Ny[k], b.Nz[k]), L(l.Lx[k], l.Ly[k], l.Lz[k]);
                const float cos_theta = glm::dot(N, L);
                if (cos_theta > 0.0f) {
                    const ShadowProbe p =
                        probe_shadow(ctx.shadow_maps[i], {b.Px[k], b.Py[k], b.Pz[k]}, N, cos_theta);
                    l.shadow[k] = p.result == ShadowResult::Blocked;
                    if constexpr (Sink::enabled)
                        l.result[k] = p.result, l.depth[k] = p.depth, l.occluder[k] = p.occluder;
                }
            }
        }
        for (int k = 0; k < kLanes; ++k) {
            // cos θ = N·L, R = 2(N·L)N − L, cos α = R·V, summed as glm::dot sums. R is
            // reflect_given_cos (lighting.h) written per component, so the loop is SIMD; a
            // test holds the recorded terms to the local model.
            l.cos_theta[k] = b.Nx[k] * l.Lx[k] + b.Ny[k] * l.Ly[k] + b.Nz[k] * l.Lz[k];
            const float twice = 2.0f * l.cos_theta[k];
            const float Rx = twice * b.Nx[k] - l.Lx[k], Ry = twice * b.Ny[k] - l.Ly[k],
                        Rz = twice * b.Nz[k] - l.Lz[k];
            l.cos_alpha[k] = Rx * Vx[k] + Ry * Vy[k] + Rz * Vz[k];
        }
        // The power of cos α (specular_gate zeroes it below where cos α <= 0).
        if (whole_n) {
            l.power = whole_power(l.cos_alpha, unsigned(m.n));
        } else {
            for (int k = 0; k < kLanes; ++k) l.power[k] = std::pow(l.cos_alpha[k], m.n);
        }
        // Per lane cos^n α as used and Schlick's weight, then per channel L_d and L_r:
        // loops over the lanes alone, so each is one run of SIMD operations. Both sides of
        // every choice are computed, then chosen: an operation done only on one side would
        // keep the loop from being one (it might raise a floating-point exception the other
        // side does not), and with it the channel loop was a fifth of a Phong frame.
        float lambert[kLanes], cos_n[kLanes], c5[kLanes];
        for (int k = 0; k < kLanes; ++k) {
            lambert[k] = lambert_cos(l.cos_theta[k]);
            cos_n[k] = specular_gate(l.cos_theta[k], l.cos_alpha[k], l.power[k]);
            const float weight = schlick_weight(l.cos_theta[k]);
            c5[k] = schlick ? weight : 0.0f;
        }
        const float K_d[3] = {m.K_d.x, m.K_d.y, m.K_d.z};
        const float K_r0[3] = {m.K_r.x, m.K_r.y, m.K_r.z}, L_pc[3] = {L_p.x, L_p.y, L_p.z};
        for (int c = 0; c < 3; ++c) {
            for (int k = 0; k < kLanes; ++k) {
                const float d = lambert_term(K_d[c], L_pc[c], lambert[k]);
                const float mixed = schlick_mix(K_r0[c], c5[k]);
                const float K_r = schlick ? mixed : K_r0[c];
                const float r = phong_specular(K_r, L_pc[c], cos_n[k]);
                Ld[c][k] += l.shadow[k] ? 0.0f : d;
                Lr[c][k] += l.shadow[k] ? 0.0f : r;
            }
        }
    }
    // Traced: the recorded lanes' records, appended in lane order, filled in place.
    sink.expect_lightings(-std::int64_t(b.recorded));  // promised when the pixels joined
    [[maybe_unused]] LightingSlot slot = sink.lighting(std::size_t(b.recorded));
    // L_c and L_p' = L_d + L_r + L_c, written back for the lanes in use.
    for (int k = 0; k < n; ++k) {
        const glm::vec3 L_d(Ld[0][k], Ld[1][k], Ld[2][k]), L_r(Lr[0][k], Lr[1][k], Lr[2][k]);
        const glm::vec3 L_c = ambient_term(m, L_d, L_r);
        const glm::vec3 L_surface = L_d + L_r + L_c;
        ctx.image.color[b.pixel[k]] = L_surface;
        if constexpr (Sink::enabled) {
            if (b.record[k] == kNone) continue;
            // The lighting, then each light's terms once more, kept term by term (the
            // loops above stay free of stores the lanes do not need).
            const glm::vec3 N(b.Nx[k], b.Ny[k], b.Nz[k]), V(Vx[k], Vy[k], Vz[k]);
            LightingRecord& r = *slot.at++;
            r.P = {b.Px[k], b.Py[k], b.Pz[k]};
            r.N = N;
            r.V = V;
            r.L_d = L_d;
            r.L_r = L_r;
            r.L_c = L_c;
            r.L_surface = L_surface;
            r.cos_beta = cos_beta_of(N, V);
            r.K_t = 0.0f;
            for (std::size_t i = 0; i < light_count; ++i) {
                const Lanes& l = lanes[i];
                const glm::vec3 L(l.Lx[k], l.Ly[k], l.Lz[k]), L_p = ctx.scene.lights[i].L_p;
                const float cos_theta = l.cos_theta[k];
                LightTermRecord& t = *slot.terms++;
                t.L = L;
                t.R = reflect_given_cos(N, L, cos_theta);
                t.cos_theta = cos_theta;
                t.cos_alpha = l.cos_alpha[k];
                t.K_r = schlick ? schlick_mix(m.K_r, schlick_weight(cos_theta)) : m.K_r;
                // A shadowed light adds nothing: cos^n α, L_d and L_r are 0, as in light_terms.
                const bool lit = !l.shadow[k];
                t.cos_n_alpha = lit ? specular_gate(cos_theta, l.cos_alpha[k], l.power[k]) : 0.0f;
                t.L_d = lit ? lambert_diffuse(m.K_d, L_p, cos_theta) : glm::vec3(0.0f);
                t.L_r = lit ? phong_specular(t.K_r, L_p, t.cos_n_alpha) : glm::vec3(0.0f);
                t.shadow = std::uint32_t(l.result[k]);
                t.shadow_depth = l.depth[k];
                t.occluder_depth = l.occluder[k];
            }
            sink.pixel_at(b.record[k])->I_p = L_surface;
        }
    }
    ctx.stats.lighting_evaluations += std::uint64_t(n);
    ctx.stats.pixels_written += std::uint64_t(n);
    b.count = 0;
    b.recorded = 0;
}

template void light_phong_batch(Context&, NoTrace&, const Material&);
template void light_phong_batch(Context&, TraceRecorder&, const Material&);

}  // namespace shadelab::detail
