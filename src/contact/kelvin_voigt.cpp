#include "hydroleg/contact/kelvin_voigt.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroleg {

KelvinVoigtContact::KelvinVoigtContact(double stiffness_N_per_m, double damping_Ns_per_m)
    : k_(stiffness_N_per_m), d_(damping_Ns_per_m) {
    if (!(std::isfinite(k_) && k_ > 0)) throw std::invalid_argument("contact: stiffness_N_per_m must be > 0");
    if (!(std::isfinite(d_) && d_ >= 0)) throw std::invalid_argument("contact: damping_Ns_per_m must be >= 0");
}

double KelvinVoigtContact::normalForce(double z, double zdot, double, double* state_rate) const {
    if (state_rate) *state_rate = 0;
    const double depth = -z;
    if (depth <= 0) return 0.0;
    return std::max(0.0, k_ * depth - d_ * zdot);
}

}  // namespace hydroleg
