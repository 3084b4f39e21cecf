#include "hydroleg/disturbance/valve_fault.h"

#include "hydroleg/util/validation.h"

#include <cmath>

namespace hydroleg {

void validate(const ValveFault& f, int num_joints) {
    const auto require = [](bool ok, const char* field, double v, const char* rule) {
        requireParam(ok, "valve_fault", field, v, rule);
    };
    require(f.joint >= 0 && f.joint < num_joints, "joint", f.joint, "must name an actuated joint");
    require(std::isfinite(f.start_s) && f.start_s >= 0, "start_s", f.start_s, "must be >= 0");
    require(f.duration_s > 0 && !std::isnan(f.duration_s), "duration_s", f.duration_s, "must be > 0");
    if (f.command) require(std::isfinite(*f.command), "command", *f.command, "must be finite");
    require(std::isfinite(f.offset), "offset", f.offset, "must be finite");
}

ValveFaults::ValveFaults(std::vector<ValveFault> faults)
    : faults_(std::move(faults)), held_(faults_.size()) {
    for (const ValveFault& f : faults_) validate(f, static_cast<int>(last_.size()));
}

double ValveFaults::apply(int joint, double t, double commanded) {
    double u = commanded;
    for (std::size_t k = 0; k < faults_.size(); ++k) {
        const ValveFault& f = faults_[k];
        if (f.joint != joint || t < f.start_s || t >= f.start_s + f.duration_s) continue;
        if (f.mode == ValveFaultMode::Offset) {
            u += f.offset;
        } else {
            if (!held_[k]) held_[k] = f.command ? *f.command : last_[joint];
            u = *held_[k];
        }
    }
    last_[joint] = u;
    return u;
}

}  // namespace hydroleg
