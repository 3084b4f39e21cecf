// The CSV's number format: nine significant digits exactly as printf's "%.9g" (and
// std::to_chars(general, 9)) writes them, in about a quarter of the time. The writer formats ~94
// numbers per control tick, and std::to_chars with a precision was 13 % of an in-air run
// (callgrind, docs/performance.md).
#pragma once

namespace hydroleg {

/// Writes v as "%.9g" does ("-0.407115346", "3.10862447e-15", "392.4", "-0", "nan", "inf")
/// at `out`, which must have room for 32 characters, and returns one past the last character.
/// Byte-identical to std::to_chars(out, out + 32, v, std::chars_format::general, 9) for every
/// double (tests/io/test_number_format.cpp compares them on millions of values).
char* formatSignificant9(char* out, double v);

}  // namespace hydroleg
