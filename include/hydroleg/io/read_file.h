// Reading a whole file: its bytes, or an InputError naming it.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hydroleg/io/yaml_check.h"

namespace hydroleg {

/// The file's bytes as they are; InputError "PATH: cannot open" when it cannot be read.
inline std::string readWholeFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string(), "cannot open");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace hydroleg
