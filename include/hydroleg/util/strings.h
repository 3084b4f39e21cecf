// Small string tests shared across subsystems.
#pragma once

#include <string>

namespace hydroleg {

inline bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace hydroleg
