// Scratch folders and file reading for the tests that write whole runs.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hydroleg::test {

/// The source tree (models/, scenarios/, docs/), as the build names it.
inline const std::string kSource = HYDROLEG_SOURCE_DIR;
inline const std::filesystem::path kRoot = HYDROLEG_SOURCE_DIR;

/// An empty folder of its own under the system's temp directory: hydroleg_<name>_<pid>.
inline std::filesystem::path scratchDir(const std::string& name) {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("hydroleg_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

/// The whole file as a string.
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// Writes `text` to `p` (a test's input file).
inline void writeText(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p);
    out << text;
}

}  // namespace hydroleg::test
