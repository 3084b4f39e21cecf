#include "hydroleg/sim/contact_force.h"

#include <algorithm>
#include <stdexcept>

namespace hydroleg {

using namespace SimTK;

namespace {

// A Simbody vector's elements as one array: each element read through Vector's operator[] is two
// calls into its helper (3 % of side to side). The state's z, its derivative and the anchors
// are contiguous; anything else is a bug here.
const double* elements(const Vector& v) {
    if (v.size() > 0 && !v.hasContiguousData()) throw std::logic_error("ground contact: a vector is not contiguous");
    return v.getContiguousScalarData();
}

double* elements(Vector& v) {
    if (v.size() > 0 && !v.hasContiguousData()) throw std::logic_error("ground contact: a vector is not contiguous");
    return v.updContiguousScalarData();
}

}  // namespace

GroundContactForce::GroundContactForce(std::vector<Patch> patches, const ContactParams& params,
                                       const Terrain& terrain)
    : patches_(std::move(patches)), params_(params), terrain_(terrain) {
    validate(params_);
    validate(terrain_);
    law_ = makeContactLaw(params_);
    for (const SoftPatch& sp : terrain_.patches) {
        ContactParams soft = params_;
        soft.stiffness_N_per_m *= sp.stiffness_scale;
        patch_laws_.push_back(makeContactLaw(soft));
    }
    if (patches_.empty()) throw std::invalid_argument("ground contact: no contact patches");
    for (const Patch& p : patches_) {
        first_point_.push_back(num_points_);
        num_points_ += static_cast<int>(p.points.size());
    }
    matter_ = &patches_.front().body.getMatterSubsystem();
}

void GroundContactForce::realizeTopology(State& s) const {
    anchors_ix_ = matter_->allocateDiscreteVariable(s, Stage::Dynamics,
                                                    new Value<Vector>(Vector(2 * num_points_, 0.0)));
    arms_ix_ = matter_->allocateZ(s, Vector(num_points_, 0.0));
}

double GroundContactForce::padArm(const State& s, int point) const {
    return elements(matter_->getZ(s))[arms_ix_ + point];
}

void GroundContactForce::realizeAcceleration(const State& s) const {
    const double* z = elements(matter_->getZ(s));
    double* zdot = elements(matter_->updZDot(s));
    if (!law_->hasState()) {  // e.g. a plain spring: the states stay 0
        for (int j = 0; j < num_points_; ++j) zdot[arms_ix_ + j] = 0;
        return;
    }
    std::vector<::Eigen::Vector3d>& p = scratch_p_;
    std::vector<::Eigen::Vector3d>& v = scratch_v_;
    const bool flat = terrain_.flat();
    for (int i = 0; i < static_cast<int>(patches_.size()); ++i) {
        pointKinematics(s, i, p, v);
        for (std::size_t k = 0; k < p.size(); ++k) {
            const int j = first_point_[i] + static_cast<int>(k);
            double rate = 0;
            if (flat) {
                law_->normalForce(p[k].z(), v[k].z(), z[arms_ix_ + j], &rate);
            } else {
                GroundPlane g;
                const ContactLaw& law = lawAt(p[k], g);
                law.normalForce(heightAbove(g, p[k]), v[k].dot(g.normal), z[arms_ix_ + j], &rate);
            }
            zdot[arms_ix_ + j] = rate;
        }
    }
}

void GroundContactForce::relaxPads(State& s) const {
    std::vector<::Eigen::Vector3d> p, v;
    Vector& z = matter_->updZ(s);
    for (int i = 0; i < static_cast<int>(patches_.size()); ++i) {
        pointKinematics(s, i, p, v);
        for (std::size_t k = 0; k < p.size(); ++k) {
            GroundPlane g;
            const ContactLaw& law = lawAt(p[k], g);
            z[arms_ix_ + first_point_[i] + static_cast<int>(k)] = law.restingState(-heightAbove(g, p[k]));
        }
    }
}

const ContactLaw& GroundContactForce::lawAt(const ::Eigen::Vector3d& p, GroundPlane& g) const {
    if (terrain_.flat()) return *law_;
    g = terrain_.planeAt(p.x(), p.y());
    return g.patch >= 0 ? *patch_laws_[g.patch] : *law_;
}

::Eigen::Vector3d GroundContactForce::pointForce(const ::Eigen::Vector3d& p, const ::Eigen::Vector3d& v,
                                                 const double* a, int j, double state) const {
    const ::Eigen::Vector2d anchor(a[2 * j], a[2 * j + 1]);
    GroundPlane g;
    const ContactLaw& law = lawAt(p, g);
    return pointContactForce(params_, law, g, p, v, anchor, state);
}

const Vector& GroundContactForce::anchors(const State& s) const {
    return static_cast<const Value<Vector>&>(matter_->getDiscreteVariable(s, anchors_ix_)).get();
}

Vector& GroundContactForce::updAnchors(State& s) const {
    return static_cast<Value<Vector>&>(matter_->updDiscreteVariable(s, anchors_ix_)).upd();
}

void GroundContactForce::pointKinematics(const State& s, int patch, std::vector<::Eigen::Vector3d>& p,
                                         std::vector<::Eigen::Vector3d>& v) const {
    const Patch& pa = patches_[patch];
    const Transform& X_GB = pa.body.getBodyTransform(s);
    const SpatialVec& V_GB = pa.body.getBodyVelocity(s);
    p.resize(pa.points.size());
    v.resize(pa.points.size());
    for (std::size_t k = 0; k < pa.points.size(); ++k) {
        const Vec3 r = X_GB.R() * pa.points[k];
        const Vec3 pos = X_GB.p() + r;
        const Vec3 vel = V_GB[1] + V_GB[0] % r;
        p[k] = ::Eigen::Vector3d(pos[0], pos[1], pos[2]);
        v[k] = ::Eigen::Vector3d(vel[0], vel[1], vel[2]);
    }
}

void GroundContactForce::calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                                   Vector&) const {
    // The wrench on each sole about its body origin is what Simbody applies; the sensors read
    // the same sum about their own origin, so there is one definition of the contact force.
    for (int i = 0; i < static_cast<int>(patches_.size()); ++i) {
        const FootWrench w = sensorWrench(s, i, Vec3(0));
        bodyForces[patches_[i].body.getMobilizedBodyIndex()] +=
            SpatialVec(Vec3(w.moment.x(), w.moment.y(), w.moment.z()),
                       Vec3(w.force.x(), w.force.y(), w.force.z()));
    }
}

void GroundContactForce::updateAnchors(State& s) const {
    std::vector<std::vector<::Eigen::Vector3d>> ps(patches_.size()), vs(patches_.size());
    for (int i = 0; i < static_cast<int>(patches_.size()); ++i) pointKinematics(s, i, ps[i], vs[i]);
    double* a = elements(updAnchors(s));
    const bool flat = terrain_.flat();
    for (int i = 0; i < static_cast<int>(patches_.size()); ++i)
        for (std::size_t k = 0; k < ps[i].size(); ++k) {
            const int j = first_point_[i] + static_cast<int>(k);
            const ::Eigen::Vector2d anchor(a[2 * j], a[2 * j + 1]);
            ::Eigen::Vector2d next;
            if (flat) {
                next = updatedAnchor(params_, *law_, ps[i][k], vs[i][k], anchor, padArm(s, j));
            } else {
                GroundPlane g;
                const ContactLaw& law = lawAt(ps[i][k], g);
                next = updatedAnchor(params_, law, g, ps[i][k], vs[i][k], anchor, padArm(s, j));
            }
            a[2 * j] = next.x();
            a[2 * j + 1] = next.y();
        }
}

void GroundContactForce::resetAnchors(State& s) const {
    std::vector<::Eigen::Vector3d> p, v;
    double* a = elements(updAnchors(s));
    for (int i = 0; i < static_cast<int>(patches_.size()); ++i) {
        pointKinematics(s, i, p, v);
        for (std::size_t k = 0; k < p.size(); ++k) {
            const int j = first_point_[i] + static_cast<int>(k);
            a[2 * j] = p[k].x();
            a[2 * j + 1] = p[k].y();
        }
    }
}

FootWrench GroundContactForce::sensorWrench(const State& s, int patch, const Vec3& sensor_station) const {
    const double* a = elements(anchors(s));
    const double* z = elements(matter_->getZ(s));
    std::vector<::Eigen::Vector3d>& p = scratch_p_;
    std::vector<::Eigen::Vector3d>& v = scratch_v_;
    pointKinematics(s, patch, p, v);
    const Patch& pa = patches_[patch];
    const Vec3 o = pa.body.getBodyTransform(s) * sensor_station;
    FootWrench w;
    w.origin = ::Eigen::Vector3d(o[0], o[1], o[2]);
    const bool flat = terrain_.flat();  // the flat path inline: the trials' hot loop
    for (std::size_t k = 0; k < p.size(); ++k) {
        const int j = first_point_[patch] + static_cast<int>(k);
        const ::Eigen::Vector3d f =
            flat ? pointContactForce(params_, *law_, p[k], v[k], ::Eigen::Vector2d(a[2 * j], a[2 * j + 1]), z[arms_ix_ + j])
                 : pointForce(p[k], v[k], a, j, z[arms_ix_ + j]);
        w.force += f;
        w.moment += (p[k] - w.origin).cross(f);
    }
    return w;
}

double GroundContactForce::normalForce(const State& s, int patch) const {
    return sensorWrench(s, patch, Vec3(0)).force.z();
}

void ContactAnchorHandler::handleEvent(State& s, Real, bool&) const {
    contact_.matterOf().getSystem().realize(s, Stage::Velocity);
    contact_.updateAnchors(s);
}

}  // namespace hydroleg
