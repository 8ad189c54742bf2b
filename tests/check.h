// Checks that print both operands and their expressions where Catch's decomposition does
// not: glm vectors (Catch shows them as "{?}" without a StringMaker), and tolerances on
// vectors. Include it after <catch2/catch.hpp>.
//
//   SHADELAB_CHECK_EQ(a, b)          a == b (any type with == and a StringMaker)
//   SHADELAB_CHECK_NEAR(a, b, tol)   |a − b| <= tol, for numbers, or per component for vectors
//   SHADELAB_REQUIRE_EQ / _NEAR      the same, stopping the test case
//
// A failure of SHADELAB_CHECK_NEAR(m.L_c, glm::vec3(0.05f), kTol) reads
//   (m.L_c) near (glm::vec3(0.05f)) within kTol failed:
//     m.L_c = (0, 0, 0)
//     glm::vec3(0.05f) = (0.0500000007, 0.0500000007, 0.0500000007)
//     largest difference 0.0500000007 > 1e-05
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>

#include <catch2/catch.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace shadelab::test {

// Nine significant digits: enough to tell any two floats apart.
template <class T>
std::string show(const T& v) {
    if constexpr (std::is_floating_point_v<T>) {
        std::ostringstream s;
        s.precision(9);
        s << v;
        return s.str();
    } else {
        return Catch::Detail::stringify(v);
    }
}

template <int N, class T, glm::qualifier Q>
std::string show(const glm::vec<N, T, Q>& v) {
    std::string s = "(";
    for (int i = 0; i < N; ++i) s += (i ? ", " : "") + show(v[i]);
    return s + ")";
}

// The largest absolute difference, per component for vectors.
inline double difference(double a, double b) {
    return std::abs(a - b);
}
template <int N, class T, glm::qualifier Q, class U, glm::qualifier P>
double difference(const glm::vec<N, T, Q>& a, const glm::vec<N, U, P>& b) {
    double d = 0.0;
    for (int i = 0; i < N; ++i) {
        const double di = std::abs(double(a[i]) - double(b[i]));
        d = std::isnan(di) ? di : std::max(d, di);
        if (std::isnan(d)) break;
    }
    return d;
}

}  // namespace shadelab::test

namespace Catch {
template <int N, class T, glm::qualifier Q>
struct StringMaker<glm::vec<N, T, Q>> {
    static std::string convert(const glm::vec<N, T, Q>& v) { return shadelab::test::show(v); }
};
}  // namespace Catch

#define SHADELAB_CHECK_EQ_IMPL_(fail, a, b)                                \
    do {                                                                   \
        const auto shadelab_a_ = (a);                                      \
        const auto shadelab_b_ = (b);                                      \
        if (shadelab_a_ == shadelab_b_) {                                  \
            SUCCEED(#a " == " #b);                                         \
        } else {                                                           \
            fail("(" #a ") == (" #b ") failed:\n  " #a " = "               \
                 << ::shadelab::test::show(shadelab_a_) << "\n  " #b " = " \
                 << ::shadelab::test::show(shadelab_b_));                  \
        }                                                                  \
    } while (false)

#define SHADELAB_CHECK_NEAR_IMPL_(fail, a, b, tol)                                         \
    do {                                                                                   \
        const auto shadelab_a_ = (a);                                                      \
        const auto shadelab_b_ = (b);                                                      \
        const double shadelab_d_ = ::shadelab::test::difference(shadelab_a_, shadelab_b_); \
        const double shadelab_tol_ = double(tol);                                          \
        if (shadelab_d_ <= shadelab_tol_) {                                                \
            SUCCEED(#a " near " #b);                                                       \
        } else {                                                                           \
            fail("(" #a ") near (" #b ") within " #tol " failed:\n  " #a " = "             \
                 << ::shadelab::test::show(shadelab_a_) << "\n  " #b " = "                 \
                 << ::shadelab::test::show(shadelab_b_) << "\n  largest difference "       \
                 << ::shadelab::test::show(shadelab_d_) << " > "                           \
                 << ::shadelab::test::show(shadelab_tol_));                                \
        }                                                                                  \
    } while (false)

#define SHADELAB_CHECK_EQ(a, b) SHADELAB_CHECK_EQ_IMPL_(FAIL_CHECK, a, b)
#define SHADELAB_REQUIRE_EQ(a, b) SHADELAB_CHECK_EQ_IMPL_(FAIL, a, b)
#define SHADELAB_CHECK_NEAR(a, b, tol) SHADELAB_CHECK_NEAR_IMPL_(FAIL_CHECK, a, b, tol)
#define SHADELAB_REQUIRE_NEAR(a, b, tol) SHADELAB_CHECK_NEAR_IMPL_(FAIL, a, b, tol)
