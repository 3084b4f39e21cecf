// Tolerances that mean what they say. doctest's Approx(x).epsilon(e) passes |a − b| <
// e·(1 + max(|a|, |b|)): for |x| ≪ 1 that is an absolute bound of e, which lets a quantity of
// 0.003 pass anywhere within ±e. These say which bound is meant:
//   CHECK_REL(actual, expected, tol)   |actual − expected| ≤ tol·|expected|
//   CHECK_ABS(actual, expected, tol)   |actual − expected| ≤ tol
// A failure prints both values and the residual. With HYDROLEG_TEST_RESIDUALS=FILE in the
// environment every check appends "file:line residual tol" to FILE, so the observed residual
// behind each tolerance can be read off (docs/testing.md, "Tolerances").
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace hydroleg::test {

/// The same double, bit for bit (a NaN equals itself; 0 and -0 differ).
inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline void logResidual(const char* file, int line, double residual, double tol, bool relative) {
    static const char* path = std::getenv("HYDROLEG_TEST_RESIDUALS");
    if (!path) return;
    if (std::FILE* f = std::fopen(path, "a")) {
        std::fprintf(f, "%s:%d %s %.3e %.3e\n", file, line, relative ? "rel" : "abs", residual, tol);
        std::fclose(f);
    }
}

/// The residual a check sees: relative to |expected| (relative) or plain.
inline double residualOf(double actual, double expected, bool relative) {
    const double d = std::abs(actual - expected);
    if (!relative) return d;
    return expected == 0 ? (d == 0 ? 0 : INFINITY) : d / std::abs(expected);
}

}  // namespace hydroleg::test

#define HYDROLEG_CHECK_NEAR_(actual, expected, tol, relative)                                                  \
    do {                                                                                                       \
        const double hl_a_ = (actual), hl_e_ = (expected), hl_t_ = (tol);                                     \
        const double hl_r_ = ::hydroleg::test::residualOf(hl_a_, hl_e_, relative);                             \
        ::hydroleg::test::logResidual(__FILE__, __LINE__, hl_r_, hl_t_, relative);                             \
        INFO(#actual " = " << hl_a_ << ", expected " << hl_e_ << (relative ? ", relative" : ", absolute")      \
                           << " residual " << hl_r_ << " against " << hl_t_);                                  \
        CHECK(hl_r_ <= hl_t_);                                                                                 \
    } while (0)

#define CHECK_REL(actual, expected, tol) HYDROLEG_CHECK_NEAR_(actual, expected, tol, true)
#define CHECK_ABS(actual, expected, tol) HYDROLEG_CHECK_NEAR_(actual, expected, tol, false)
