#include "hydroleg/model/gain_table.h"

#include <stdexcept>

namespace hydroleg {

GainMode parseGainMode(const std::string& name) {
    if (name == "low") return GainMode::Low;
    if (name == "middle") return GainMode::Middle;
    if (name == "high") return GainMode::High;
    throw std::invalid_argument("unknown gain mode '" + name + "' (expected low, middle or high)");
}

const char* gainModeName(GainMode mode) {
    switch (mode) {
        case GainMode::Low: return "low";
        case GainMode::Middle: return "middle";
        case GainMode::High: return "high";
    }
    return "?";
}

double blendOf(GainMode mode) {
    switch (mode) {
        case GainMode::Low: return -1.0;
        case GainMode::Middle: return 0.0;
        case GainMode::High: return 1.0;
    }
    return 0.0;
}

const GainRow& GainTable::row(GainMode mode) const {
    switch (mode) {
        case GainMode::Low: return low;
        case GainMode::High: return high;
        case GainMode::Middle: break;
    }
    return middle;
}

GainRow& GainTable::row(GainMode mode) {
    return const_cast<GainRow&>(static_cast<const GainTable&>(*this).row(mode));
}

}  // namespace hydroleg
