// What every hydroleg figure shares: gnuplot's string quoting, the check that gnuplot is
// installed, and running a script that must leave its PNGs behind.
#pragma once

#include <string>
#include <vector>

namespace hydroleg {

/// A string inside gnuplot single quotes.
std::string gnuplotString(const std::string& s);

/// std::runtime_error (saying how to install it) when gnuplot is not on PATH.
void requireGnuplot(const char* who);

/// Runs `gnuplot script`; std::runtime_error with its output if it fails or leaves any of
/// `pngs` missing or empty.
void runGnuplotScript(const std::string& script, const std::vector<std::string>& pngs);

}  // namespace hydroleg
