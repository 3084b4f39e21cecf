#include "hydroleg/contact/kelvin_voigt.h"

#include "hydroleg/contact/contact_laws.h"
#include "hydroleg/contact/ground_contact.h"
#include "hydroleg/util/validation.h"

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

ContactLawEntry kelvinVoigtLaw() {
    ContactLawEntry e;
    e.name = "kelvin_voigt";
    e.read = [](YamlMap& c, ContactParams& p) { p.damping_Ns_per_m = c.required("damping_Ns_per_m").asDouble(0, 1e6); };
    e.validate = [](const ContactParams& p) {
        requireParam(std::isfinite(p.stiffness_N_per_m) && p.stiffness_N_per_m > 0, "contact", "stiffness_N_per_m",
                     p.stiffness_N_per_m, "must be > 0");
        requireParam(std::isfinite(p.damping_Ns_per_m) && p.damping_Ns_per_m >= 0, "contact", "damping_Ns_per_m",
                     p.damping_Ns_per_m, "must be >= 0");
    };
    e.make = [](const ContactParams& p) -> std::unique_ptr<ContactLaw> {
        return std::make_unique<KelvinVoigtContact>(p.stiffness_N_per_m, p.damping_Ns_per_m);
    };
    return e;
}

}  // namespace hydroleg
