#include "hydroleg/io/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace hydroleg {

namespace {

constexpr int kDigits = 9;

// The slow exact path: libstdc++'s printf-exact formatting.
char* exactFormat(char* out, double v) {
    return std::to_chars(out, out + 32, v, std::chars_format::general, kDigits).ptr;
}

// 10^0 … 10^27, all exact in the x87 80-bit long double (5^27 < 2^63).
constexpr long double kPow10[] = {1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
                                  1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
                                  1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};
constexpr int kMaxShift = 27;

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// a·10^shift with one rounding (relative error ≤ 2^-64), or NaN when 10^|shift| is not exact.
long double scaled(double a, int shift) {
    if (shift > kMaxShift || shift < -kMaxShift) return std::numeric_limits<long double>::quiet_NaN();
    return shift >= 0 ? static_cast<long double>(a) * kPow10[shift] : static_cast<long double>(a) / kPow10[-shift];
}

// n ≤ 9 digits of d (which has 9 readable past it), at out (which has 9 writable): copied as a
// whole 9 and the end put after the n-th, cheaper than n byte copies.
char* writeDigits(char* out, const char* d, int n) {
    std::memcpy(out, d, kDigits);
    return out + n;
}

}  // namespace

char* formatSignificant9(char* out, double v) {
    // Without a 64-bit-mantissa long double the rounding below is not provably right: exact path.
    if constexpr (std::numeric_limits<long double>::digits < 64) return exactFormat(out, v);
    if (!std::isfinite(v) || v == 0) return exactFormat(out, v);
    const double a = std::fabs(v);
    // The decimal exponent e with 10^8 ≤ a·10^(8−e) < 10^9: estimated from the binary one,
    // then corrected (the estimate is off by at most one).
    std::uint64_t bits;
    std::memcpy(&bits, &a, sizeof bits);
    const int bexp = static_cast<int>(bits >> 52) - 1023;  // a = 1.f·2^bexp (subnormals: below, exact path)
    int e = (bexp * 78913) >> 18;  // floor(bexp·log10 2) for |bexp| < 2600 (an arithmetic shift floors)
    long double m = scaled(a, kDigits - 1 - e);
    if (!(m == m)) return exactFormat(out, v);
    if (m >= kPow10[kDigits]) m = scaled(a, kDigits - 1 - ++e);
    else if (m < kPow10[kDigits - 1]) m = scaled(a, kDigits - 1 - --e);
    if (!(m == m) || m >= kPow10[kDigits] || m < kPow10[kDigits - 1]) return exactFormat(out, v);
    // Round to an integer. m carries a relative error ≤ 2^-64 (≤ 6e-11 absolute here), so only
    // a value this close to a rounding midpoint could round the wrong way: those take the
    // exact path (about one value in a million).
    std::int64_t digits = static_cast<std::int64_t>(m);  // 0 < m < 1e9: truncation is floor
    const long double frac = m - static_cast<long double>(digits);
    if (frac > 0.5L - 1e-6L && frac < 0.5L + 1e-6L) return exactFormat(out, v);
    if (frac > 0.5L) ++digits;
    if (digits == 1000000000) digits = 100000000, ++e;  // 9.999999995e… rounds up a decade

    // the nine digits: the first, then four pairs from a table, in 32-bit unsigned arithmetic
    // (digits < 10^9), where a division by a constant is a multiply and a shift; zero-padded so
    // that writeDigits may copy nine from any of the first ten
    char d[2 * kDigits] = {};
    const auto dig = static_cast<std::uint32_t>(digits);
    d[0] = static_cast<char>('0' + dig / 100000000u);
    const std::uint32_t rest = dig % 100000000u, hi = rest / 10000u, lo = rest % 10000u;
    std::memcpy(d + 1, kPairs + 2 * (hi / 100u), 2);
    std::memcpy(d + 3, kPairs + 2 * (hi % 100u), 2);
    std::memcpy(d + 5, kPairs + 2 * (lo / 100u), 2);
    std::memcpy(d + 7, kPairs + 2 * (lo % 100u), 2);
    int n = kDigits;  // significant digits left once trailing zeros go (as %g drops them)
    while (n > 1 && d[n - 1] == '0') --n;

    if (v < 0) *out++ = '-';
    if (e < -4 || e >= kDigits) {  // %g's scientific form: d.ddde±XX
        *out++ = d[0];
        if (n > 1) *out++ = '.', out = writeDigits(out, d + 1, n - 1);
        *out++ = 'e';
        *out++ = e < 0 ? '-' : '+';
        const int x = e < 0 ? -e : e;
        if (x >= 100) *out++ = static_cast<char>('0' + x / 100);
        *out++ = static_cast<char>('0' + x / 10 % 10);
        *out++ = static_cast<char>('0' + x % 10);
        return out;
    }
    if (e >= 0) {  // ddd.ddd
        out = writeDigits(out, d, e + 1);
        if (n > e + 1) *out++ = '.', out = writeDigits(out, d + e + 1, n - e - 1);
        return out;
    }
    std::memcpy(out, "0.000", 5);  // 0.000ddd: -e − 1 ≤ 3 zeros after the point
    out += 2 + (-e - 1);
    return writeDigits(out, d, n);
}

}  // namespace hydroleg
