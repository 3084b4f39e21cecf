#include "hydroleg/contact/ground_contact.h"

#include "hydroleg/contact/contact_laws.h"
#include "hydroleg/util/validation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroleg {

void validate(const ContactParams& p) {
    const auto require = [](bool ok, const char* field, double v, const char* rule) {
        requireParam(ok, "contact", field, v, rule);
    };
    contactLaw(p.law).validate(p);  // the law's own figures, the stiffness among them
    require(std::isfinite(p.dissipation_s_per_m) && p.dissipation_s_per_m >= 0,
            "dissipation_s_per_m", p.dissipation_s_per_m, "must be >= 0");
    require(std::isfinite(p.friction_coefficient) && p.friction_coefficient >= 0,
            "friction_coefficient", p.friction_coefficient, "must be >= 0");
    require(std::isfinite(p.tangential_stiffness_N_per_m) && p.tangential_stiffness_N_per_m > 0,
            "tangential_stiffness_N_per_m", p.tangential_stiffness_N_per_m, "must be > 0");
    require(std::isfinite(p.tangential_damping_Ns_per_m) && p.tangential_damping_Ns_per_m >= 0,
            "tangential_damping_Ns_per_m", p.tangential_damping_Ns_per_m, "must be >= 0");
    require(std::isfinite(p.anchor_update_hz) && p.anchor_update_hz > 0,
            "anchor_update_hz", p.anchor_update_hz, "must be > 0");
}

PadMaterial padMaterial(const ContactParams& c) {
    PadMaterial m;
    m.stiffness_N_per_m = c.stiffness_N_per_m;
    m.loss_factor = c.loss_factor;
    m.reference_frequency_hz = c.reference_frequency_hz;
    m.relaxation_time_s = c.relaxation_time_s;
    return m;
}

PadSprings padSprings(const ContactParams& c) { return padSprings(padMaterial(c)); }

double normalContactForce(const ContactParams& c, const PadSprings& springs, double z, double zdot,
                          double arm, double* arm_rate) {
    const double depth = -z, rate = -zdot;
    const PadResponse pad = padResponse(springs, depth, arm);
    if (arm_rate) *arm_rate = pad.arm_rate_mps;
    if (!pad.in_contact) return 0.0;
    const double hunt_crossley = depth > 0 ? springs.relaxed_N_per_m * c.dissipation_s_per_m * depth * rate : 0.0;
    return std::max(0.0, pad.force_N + hunt_crossley);
}

ZenerPadContact::ZenerPadContact(const ContactParams& c) : params_(c), springs_(padSprings(c)) {}

double ZenerPadContact::normalForce(double z, double zdot, double state, double* state_rate) const {
    return normalContactForce(params_, springs_, z, zdot, state, state_rate);
}

std::unique_ptr<ContactLaw> makeContactLaw(const ContactParams& c) { return contactLaw(c.law).make(c); }

ContactLawEntry zenerPadLaw() {
    ContactLawEntry e;
    e.name = "zener_pad";
    e.read = [](YamlMap& c, ContactParams& p) {
        p.loss_factor = c.required("loss_factor").asDouble(0, 2);
        p.reference_frequency_hz = c.required("reference_frequency_hz").asDouble(0.01, 1000);
        const YamlField tau = c.required("relaxation_time_s");
        p.relaxation_time_s = tau.asDouble(1e-4, 10);
        if (p.loss_factor * 2 * M_PI * p.reference_frequency_hz * p.relaxation_time_s >= 1)
            tau.fail("loss_factor · 2π · reference_frequency_hz · relaxation_time_s must be < 1 (a Zener "
                     "pad with that loss at that frequency needs a shorter relaxation time)");
        p.dissipation_s_per_m = c.required("dissipation_s_per_m").asDouble(0, 1e3);
    };
    e.validate = [](const ContactParams& p) { validate(padMaterial(p)); };
    e.make = [](const ContactParams& p) -> std::unique_ptr<ContactLaw> { return std::make_unique<ZenerPadContact>(p); };
    return e;
}

Eigen::Vector3d pointContactForce(const ContactParams& c, const ContactLaw& law, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& v, const Eigen::Vector2d& anchor, double state) {
    const double fn = law.normalForce(p.z(), v.z(), state);
    if (fn <= 0) return Eigen::Vector3d::Zero();
    Eigen::Vector2d ft = -(c.tangential_stiffness_N_per_m * (p.head<2>() - anchor) +
                           c.tangential_damping_Ns_per_m * v.head<2>());
    const double limit = c.friction_coefficient * fn, mag = ft.norm();
    if (mag > limit) ft *= limit / mag;
    return {ft.x(), ft.y(), fn};
}

Eigen::Vector3d pointContactForce(const ContactParams& c, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& v, const Eigen::Vector2d& anchor) {
    return pointContactForce(c, *makeContactLaw(c), p, v, anchor, 0.0);
}

namespace {

/// The stick spring's stretch and the point's velocity within the plane g, from the anchor
/// lifted onto the plane.
void tangential(const GroundPlane& g, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                const Eigen::Vector2d& anchor, Eigen::Vector3d& stretch, Eigen::Vector3d& vel) {
    const Eigen::Vector3d a(anchor.x(), anchor.y(), g.height_m + g.gradient.dot(anchor - g.at));
    const Eigen::Vector3d s = p - a;
    stretch = s - s.dot(g.normal) * g.normal;
    vel = v - v.dot(g.normal) * g.normal;
}

}  // namespace

Eigen::Vector3d pointContactForce(const ContactParams& c, const ContactLaw& law, const GroundPlane& g,
                                  const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                  const Eigen::Vector2d& anchor, double state) {
    const double fn = law.normalForce(heightAbove(g, p), v.dot(g.normal), state);
    if (fn <= 0) return Eigen::Vector3d::Zero();
    Eigen::Vector3d s, vt;
    tangential(g, p, v, anchor, s, vt);
    Eigen::Vector3d ft = -(c.tangential_stiffness_N_per_m * s + c.tangential_damping_Ns_per_m * vt);
    const double limit = c.friction_coefficient * fn, mag = ft.norm();
    if (mag > limit) ft *= limit / mag;
    return ft + fn * g.normal;
}

Eigen::Vector2d updatedAnchor(const ContactParams& c, const ContactLaw& law, const GroundPlane& g,
                              const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Vector2d& anchor,
                              double state) {
    const double above = heightAbove(g, p);
    const Eigen::Vector3d foot = p - above * g.normal;  // the point's foot on the plane, along its normal
    const double fn = law.normalForce(above, v.dot(g.normal), state);
    if (fn <= 0) return foot.head<2>();  // unloaded: re-seated under itself
    Eigen::Vector3d s, vt;
    tangential(g, p, v, anchor, s, vt);
    const double max_stretch = c.friction_coefficient * fn / c.tangential_stiffness_N_per_m;
    const double n = s.norm();
    if (n <= max_stretch) return anchor;
    return (foot - s * (max_stretch / n)).head<2>();  // slipped to the cone's edge, in plan
}

Eigen::Vector2d updatedAnchor(const ContactParams& c, const ContactLaw& law, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& v, const Eigen::Vector2d& anchor, double state) {
    const double fn = law.normalForce(p.z(), v.z(), state);
    if (fn <= 0) return p.head<2>();
    const Eigen::Vector2d s = p.head<2>() - anchor;
    const double max_stretch = c.friction_coefficient * fn / c.tangential_stiffness_N_per_m;
    const double n = s.norm();
    if (n <= max_stretch) return anchor;
    return p.head<2>() - s * (max_stretch / n);
}

Eigen::Vector2d updatedAnchor(const ContactParams& c, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& v, const Eigen::Vector2d& anchor) {
    return updatedAnchor(c, *makeContactLaw(c), p, v, anchor, 0.0);
}

}  // namespace hydroleg
