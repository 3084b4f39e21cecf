#include "hydroleg/contact/hunt_crossley.h"

#include "hydroleg/contact/contact_laws.h"
#include "hydroleg/contact/ground_contact.h"
#include "hydroleg/util/validation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroleg {

HuntCrossleyContact::HuntCrossleyContact(double stiffness_N_per_m, double dissipation_s_per_m)
    : k_(stiffness_N_per_m), d_(dissipation_s_per_m) {
    if (!(std::isfinite(k_) && k_ > 0)) throw std::invalid_argument("contact: stiffness_N_per_m must be > 0");
    if (!(std::isfinite(d_) && d_ >= 0)) throw std::invalid_argument("contact: dissipation_s_per_m must be >= 0");
}

double HuntCrossleyContact::normalForce(double z, double zdot, double, double* state_rate) const {
    if (state_rate) *state_rate = 0;
    const double depth = -z;
    if (depth <= 0) return 0.0;
    return k_ * depth * std::max(0.0, 1.0 - d_ * zdot);  // δ̇ = −ż
}

ContactLawEntry huntCrossleyLaw() {
    ContactLawEntry e;
    e.name = "hunt_crossley";
    e.read = [](YamlMap& c, ContactParams& p) {
        p.dissipation_s_per_m = c.required("dissipation_s_per_m").asDouble(0, 1e3);
    };
    e.validate = [](const ContactParams& p) {  // the dissipation is checked with the common figures
        requireParam(std::isfinite(p.stiffness_N_per_m) && p.stiffness_N_per_m > 0, "contact", "stiffness_N_per_m",
                     p.stiffness_N_per_m, "must be > 0");
    };
    e.make = [](const ContactParams& p) -> std::unique_ptr<ContactLaw> {
        return std::make_unique<HuntCrossleyContact>(p.stiffness_N_per_m, p.dissipation_s_per_m);
    };
    return e;
}

}  // namespace hydroleg
