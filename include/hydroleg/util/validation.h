// One way to reject a bad parameter: std::invalid_argument "<what> <field> = <value>: <rule>".
// Constructors and validate() functions use it so every message has the same shape.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace hydroleg {

inline void requireParam(bool ok, const char* what, const char* field, double value,
                         const char* rule) {
    if (ok) return;
    std::ostringstream msg;
    msg << what << " " << field << " = " << value << ": " << rule;
    throw std::invalid_argument(msg.str());
}

}  // namespace hydroleg
