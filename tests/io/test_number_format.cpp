// The CSV's fast "%.9g" against libstdc++'s exact std::to_chars(general, 9), byte for byte: on
// fixed edge cases, on values built to sit on and beside rounding midpoints and decade edges,
// and on random doubles over every exponent the runs write (and beyond, where the fast path
// hands over to the exact one).
#include "hydroleg/io/number_format.h"

#include <doctest/doctest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

using namespace hydroleg;

namespace {
std::string fast(double v) {
    char buf[32];
    return std::string(buf, formatSignificant9(buf, v));
}
std::string exact(double v) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9).ptr);
}
// Counts disagreements and reports the first few (a CHECK per value would flood the log).
struct Compare {
    long mismatches = 0;
    void operator()(double v) {
        const std::string f = fast(v), e = exact(v);
        if (f != e && ++mismatches <= 5) MESSAGE("value ", v, ": fast ", f, " exact ", e);
    }
};
}  // namespace

TEST_CASE("formatSignificant9 writes what %.9g writes: fixed cases") {
    CHECK(fast(0.0) == "0");
    CHECK(fast(-0.0) == "-0");
    CHECK(fast(392.4) == "392.4");
    CHECK(fast(-0.407115346) == "-0.407115346");
    CHECK(fast(3.10862447e-15) == "3.10862447e-15");
    CHECK(fast(-2.5e-7) == "-2.5e-07");
    CHECK(fast(1e9) == "1e+09");
    CHECK(fast(999999999.4) == "999999999");
    CHECK(fast(999999999.6) == "1e+09");
    CHECK(fast(0.0001) == "0.0001");
    CHECK(fast(0.00001) == "1e-05");
    CHECK(fast(123456789012.0) == "1.23456789e+11");
    CHECK(fast(1e-300) == "1e-300");
    CHECK(fast(std::numeric_limits<double>::quiet_NaN()) == exact(std::numeric_limits<double>::quiet_NaN()));
    CHECK(fast(std::numeric_limits<double>::infinity()) == "inf");
    CHECK(fast(-std::numeric_limits<double>::infinity()) == "-inf");
    Compare cmp;
    for (double v : {std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min(),
                     std::numeric_limits<double>::max(), std::numeric_limits<double>::epsilon(), 0.1, 0.5,
                     1.0, 2.0, 10.0, 0.3, 1.0 / 3.0, 2.0 / 3.0, 9.5, 99999999.95, 0.000999999999})
        cmp(v), cmp(-v);
    CHECK(cmp.mismatches == 0);
}

TEST_CASE("formatSignificant9 writes what %.9g writes: midpoints, decade edges and random doubles") {
    std::mt19937_64 rng(20261217);
    Compare cmp;
    // Nine-digit numbers and their half-way points, at every decade from 1e-25 to 1e25, with the
    // doubles on either side: where rounding to nine digits is decided by the last bits.
    std::uniform_int_distribution<std::int64_t> nine(100000000, 999999999);
    for (int x = -25; x <= 25; ++x)
        for (int k = 0; k < 2000; ++k) {
            const double mid = (static_cast<double>(nine(rng)) + 0.5) * std::pow(10.0, x - 8);
            const double edge = (k % 2 ? 999999999.5 : 99999999.95) * std::pow(10.0, x - 8);
            for (double v : {mid, edge}) {
                cmp(v);
                cmp(std::nextafter(v, 0.0));
                cmp(std::nextafter(v, 1e300));
                cmp(-v);
            }
        }
    // Random doubles: exponents 1e-30 … 1e30 uniformly, random mantissa bits.
    std::uniform_real_distribution<double> decade(-30, 30);
    for (int k = 0; k < 1000000; ++k) cmp((k % 2 ? 1 : -1) * std::pow(10.0, decade(rng)));
    // Any bit pattern at all (subnormals, huge values, NaNs included).
    for (int k = 0; k < 200000; ++k) {
        const std::uint64_t bits = rng();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        cmp(v);
    }
    CHECK(cmp.mismatches == 0);
}
