#include "hydroleg/contact/ground_contact.h"

#include "hydroleg/util/validation.h"

#include <algorithm>
#include <cmath>

namespace hydroleg {

void validate(const ContactParams& p) {
    const auto require = [](bool ok, const char* field, double v, const char* rule) {
        requireParam(ok, "contact", field, v, rule);
    };
    require(std::isfinite(p.stiffness_N_per_m) && p.stiffness_N_per_m > 0, "stiffness_N_per_m",
            p.stiffness_N_per_m, "must be > 0");
    require(std::isfinite(p.dissipation_s_per_m) && p.dissipation_s_per_m >= 0,
            "dissipation_s_per_m", p.dissipation_s_per_m, "must be >= 0");
    require(std::isfinite(p.friction_coefficient) && p.friction_coefficient >= 0,
            "friction_coefficient", p.friction_coefficient, "must be >= 0");
    require(std::isfinite(p.tangential_stiffness_N_per_m) && p.tangential_stiffness_N_per_m > 0,
            "tangential_stiffness_N_per_m", p.tangential_stiffness_N_per_m, "must be > 0");
    require(std::isfinite(p.tangential_damping_Ns_per_m) && p.tangential_damping_Ns_per_m >= 0,
            "tangential_damping_Ns_per_m", p.tangential_damping_Ns_per_m, "must be >= 0");
}

namespace {
double normalForce(const ContactParams& c, double z, double zdot) {
    if (z >= 0) return 0.0;
    const double depth = -z, rate = -zdot;
    return std::max(0.0, c.stiffness_N_per_m * depth * (1 + c.dissipation_s_per_m * rate));
}
}  // namespace

Eigen::Vector3d pointContactForce(const ContactParams& c, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& v, const Eigen::Vector2d& anchor) {
    const double fn = normalForce(c, p.z(), v.z());
    if (fn <= 0) return Eigen::Vector3d::Zero();
    Eigen::Vector2d ft = -(c.tangential_stiffness_N_per_m * (p.head<2>() - anchor) +
                           c.tangential_damping_Ns_per_m * v.head<2>());
    const double limit = c.friction_coefficient * fn, mag = ft.norm();
    if (mag > limit) ft *= limit / mag;
    return {ft.x(), ft.y(), fn};
}

Eigen::Vector2d updatedAnchor(const ContactParams& c, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& v, const Eigen::Vector2d& anchor) {
    const double fn = normalForce(c, p.z(), v.z());
    if (fn <= 0) return p.head<2>();
    const Eigen::Vector2d s = p.head<2>() - anchor;
    const double max_stretch = c.friction_coefficient * fn / c.tangential_stiffness_N_per_m;
    const double n = s.norm();
    if (n <= max_stretch) return anchor;
    return p.head<2>() - s * (max_stretch / n);
}

}  // namespace hydroleg
