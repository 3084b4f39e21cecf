#include "hydroleg/render/robot_scene.h"
#include "hydroleg/sim/eigen_simtk.h"

#include <cmath>

namespace hydroleg {

namespace {

Eigen::Isometry3d toIsometry(const SimTK::Transform& X) {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.linear()(r, c) = X.R()[r][c];
    out.translation() = toEigen(X.p());
    return out;
}

Rgb toRgb(const SimTK::Vec3& c) {
    // Simbody marks "no colour set" with negative components.
    if (c[0] < 0) return Rgb{};
    return {float(c[0]), float(c[1]), float(c[2])};
}

/// Simbody's decoration visitor: each shape we can draw goes into the scene, placed in ground.
class SceneCollector final : public SimTK::DecorativeGeometryImplementation {
public:
    SceneCollector(Scene& scene, const SimTK::Transform& X_GD, const SimTK::Vec3& scale,
                   const Rgb* override_color)
        : scene_(scene), X_GD_(X_GD), scale_(scale), override_(override_color) {}

    void implementBrickGeometry(const SimTK::DecorativeBrick& g) override {
        SceneBox b;
        b.pose = toIsometry(X_GD_);
        b.half = toEigen(g.getHalfLengths().elementwiseMultiply(scale_));
        b.color = colorOf(g);
        scene_.world.boxes.push_back(b);
    }
    void implementCylinderGeometry(const SimTK::DecorativeCylinder& g) override {
        SceneCylinder c;  // Simbody's cylinder runs along its y axis, ours along z
        c.pose = toIsometry(X_GD_ * SimTK::Transform(SimTK::Rotation(-M_PI / 2, SimTK::XAxis)));
        c.radius = g.getRadius() * scale_[0];
        c.half_length = g.getHalfHeight() * scale_[1];
        c.color = colorOf(g);
        scene_.world.cylinders.push_back(c);
    }
    void implementSphereGeometry(const SimTK::DecorativeSphere& g) override {
        // On a tinted leg the joint housings are drawn a darker shade of the leg's colour.
        const Rgb c = override_ ? mix(*override_, Rgb{0.15f, 0.15f, 0.18f}, 0.45) : colorOf(g);
        scene_.world.spheres.push_back({toEigen(X_GD_.p()), g.getRadius() * scale_[0], c});
    }
    void implementLineGeometry(const SimTK::DecorativeLine& g) override {
        scene_.world.lines.push_back({toEigen(X_GD_ * g.getPoint1()), toEigen(X_GD_ * g.getPoint2()), colorOf(g)});
    }
    // Shapes the robot does not use are not drawn.
    void implementPointGeometry(const SimTK::DecorativePoint&) override {}
    void implementCircleGeometry(const SimTK::DecorativeCircle&) override {}
    void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid&) override {}
    void implementFrameGeometry(const SimTK::DecorativeFrame&) override {}
    void implementTextGeometry(const SimTK::DecorativeText&) override {}
    void implementMeshGeometry(const SimTK::DecorativeMesh&) override {}
    void implementMeshFileGeometry(const SimTK::DecorativeMeshFile&) override {}
    void implementTorusGeometry(const SimTK::DecorativeTorus&) override {}
    void implementArrowGeometry(const SimTK::DecorativeArrow&) override {}
    void implementConeGeometry(const SimTK::DecorativeCone&) override {}

private:
    Rgb colorOf(const SimTK::DecorativeGeometry& g) const { return override_ ? *override_ : toRgb(g.getColor()); }
    Scene& scene_;
    SimTK::Transform X_GD_;
    SimTK::Vec3 scale_;
    const Rgb* override_;
};

}  // namespace

std::vector<SceneBox> RobotSceneBuilder::terrainSlabs(const Terrain& t, const Eigen::Vector2d& centre, double reach) {
    std::vector<SceneBox> out;
    if (t.flat()) return out;
    const double cx = centre.x(), cy = centre.y();
    const auto slab = [&](double x0, double x1, double y0, double y1, double z, double pitch, Rgb color) {
        if (x1 <= x0 || y1 <= y0) return;
        SceneBox b;
        const double len = (x1 - x0) / std::cos(pitch);
        b.pose = Eigen::Translation3d(0.5 * (x0 + x1), 0.5 * (y0 + y1), z) *
                 Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY());
        b.half = Eigen::Vector3d(0.5 * len, 0.5 * (y1 - y0), 0.0015);
        b.color = color;
        out.push_back(b);
    };
    const double lo = cx - reach, hi = cx + reach, ylo = cy - reach, yhi = cy + reach;
    // each step's higher (tan) or lower (slate) floor, each slope's tilted plane, each soft patch (violet)
    for (const FloorStep& st : t.steps) {
        const double x0 = std::max(lo, st.x_m);
        const double h = t.height(x0 + 1e-6, 0);
        slab(x0, hi, ylo, yhi, std::max(h, 0.0) + 0.002, 0,
             st.height_m > 0 ? Rgb{0.80f, 0.68f, 0.45f} : Rgb{0.40f, 0.47f, 0.60f});
    }
    for (const FloorSlope& sl : t.slopes) {
        const double x0 = std::max(lo, sl.start_x_m);
        const double xm = 0.5 * (x0 + hi);
        slab(x0, hi, ylo, yhi, t.height(xm, 0) + 0.002, sl.grade_x_rad, Rgb{0.72f, 0.62f, 0.42f});
    }
    for (const SoftPatch& p : t.patches)
        slab(p.x_min_m, p.x_max_m, p.y_min_m, p.y_max_m, t.height(0.5 * (p.x_min_m + p.x_max_m), 0) + 0.003, 0,
             Rgb{0.62f, 0.45f, 0.80f});
    return out;
}

double forceArrowScale(double robot_weight_N) { return robot_weight_N > 0 ? 0.6 / robot_weight_N : 0; }

RobotSceneBuilder::RobotSceneBuilder(const Humanoid& robot, const CameraConfig& camera)
    : robot_(robot), camera_(camera) {
    const SimTK::MultibodySystem& sys = robot.system();
    sys.calcDecorativeGeometryAndAppend(sys.getDefaultState(), SimTK::Stage::Topology, geometry_);
    const auto& matter = robot.matter();
    leg_of_body_.assign(matter.getNumBodies(), -1);
    for (const UrdfLink& link : robot.model().tree.links) {
        const int index = robot.body(link.name).getMobilizedBodyIndex();
        if (link.name.rfind("l_", 0) == 0) leg_of_body_[index] = 0;
        if (link.name.rfind("r_", 0) == 0) leg_of_body_[index] = 1;
    }
    weight_N_ = robot.model().tree.totalMass() * robot.model().gravity_mps2;
}

std::vector<BodyShapes> RobotSceneBuilder::bodyShapes() const {
    const auto& matter = robot_.matter();
    std::vector<BodyShapes> out;
    for (int body = 1; body < matter.getNumBodies(); ++body) {
        BodyShapes b;
        b.leg = body < int(leg_of_body_.size()) ? leg_of_body_[body] : -1;
        Scene scene;
        for (const SimTK::DecorativeGeometry& g : geometry_) {
            if (g.getBodyId() != body) continue;
            SimTK::Vec3 scale = g.getScaleFactors();
            for (int k = 0; k < 3; ++k)
                if (scale[k] <= 0) scale[k] = 1;
            SceneCollector collect(scene, g.getTransform(), scale, nullptr);
            g.implementGeometry(collect);
        }
        if (scene.world.boxes.empty() && scene.world.cylinders.empty() && scene.world.spheres.empty() &&
            scene.world.lines.empty())
            continue;
        for (const UrdfLink& link : robot_.model().tree.links)
            if (robot_.body(link.name).getMobilizedBodyIndex() == body) b.link = link.name;
        b.shapes = std::move(scene.world);
        out.push_back(std::move(b));
    }
    return out;
}

Scene RobotSceneBuilder::build(const TickSample& sample) const {
    const SimTK::State& s = *sample.state;
    const auto& matter = robot_.matter();
    Scene scene;
    const Eigen::Vector3d pelvis = toEigen(sample.pelvis);
    scene.camera.target = pelvis - Eigen::Vector3d(0, 0, camera_.target_below_pelvis_m);
    scene.camera.azimuth_deg = camera_.azimuth_deg;
    scene.camera.elevation_deg = camera_.elevation_deg;
    scene.camera.distance_m = camera_.distance_m;
    scene.camera.fov_y_deg = camera_.fov_y_deg;
    scene.ground_center = pelvis.head<2>();

    const Rgb leg_color[2] = {gainModeColor(sample.l_blend), gainModeColor(sample.r_blend)};
    for (const SimTK::DecorativeGeometry& g : geometry_) {
        const int body = g.getBodyId();
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(body));
        const SimTK::Transform X_GD = mb.getBodyTransform(s) * g.getTransform();
        SimTK::Vec3 scale = g.getScaleFactors();
        for (int k = 0; k < 3; ++k)
            if (scale[k] <= 0) scale[k] = 1;  // Simbody: non-positive means "default"
        const int leg = body < int(leg_of_body_.size()) ? leg_of_body_[body] : -1;
        SceneCollector collect(scene, X_GD, scale, leg >= 0 ? &leg_color[leg] : nullptr);
        g.implementGeometry(collect);
    }

    // Scripted pushes that are on: an arrow onto the point pushed, its length the force's.
    if (const PushForce* pushes = robot_.pushes()) {
        for (const PushForce::Applied& a : pushes->pushes()) {
            if (!pushActive(a.push, sample.time)) continue;
            const SimTK::Vec3 w = a.body.findStationLocationInGround(
                s, SimTK::Vec3(a.push.point.x(), a.push.point.y(), a.push.point.z()));
            SceneArrow arrow;
            arrow.head = Eigen::Vector3d(w[0], w[1], w[2]);
            arrow.tail = arrow.head - forceArrowScale(weight_N_) * 2 * a.push.force_N;
            arrow.radius = 0.018;
            arrow.color = {0.85f, 0.05f, 0.05f};
            scene.overlay.arrows.push_back(arrow);
        }
    }
    const GroundContactForce* contact = robot_.contact();
    if (!contact) return scene;
    for (const SceneBox& b : terrainSlabs(contact->terrain(), Eigen::Vector2d(scene.ground_center.x(), 0),
                                          scene.ground_half_size_m))
        scene.world.boxes.push_back(b);
    // Support polygon: every sole point on or in the ground.
    std::vector<Eigen::Vector2d> touching;
    for (int leg = 0; leg < 2; ++leg) {
        const SimTK::MobilizedBody& foot = robot_.foot(leg == 0);
        for (const Eigen::Vector3d& p : robot_.model().solePoints()) {
            const SimTK::Vec3 w = foot.findStationLocationInGround(s, SimTK::Vec3(p.x(), p.y(), p.z()));
            if (w[2] - contact->terrain().height(w[0], w[1]) <= 1e-4) touching.emplace_back(w[0], w[1]);
        }
    }
    const std::vector<Eigen::Vector2d> hull = convexHull(touching);
    if (hull.size() >= 3) {
        ScenePolygon poly;
        poly.color = {0.95f, 0.78f, 0.15f};
        for (const auto& p : hull) poly.points.emplace_back(p.x(), p.y(), contact->terrain().height(p.x(), p.y()) + 0.001);
        scene.overlay.polygons.push_back(poly);
    }
    // Ground reaction of each sole, drawn from its centre of pressure.
    const double scale = forceArrowScale(weight_N_);
    for (int leg = 0; leg < 2; ++leg) {
        const FootWrench& w = sample.soles[leg];
        const auto cop = zmpFromWrenches(w, FootWrench{}, 0.0, robot_.model().min_zmp_load_N);
        if (!cop) continue;
        SceneArrow a;
        a.tail = Eigen::Vector3d(cop->x(), cop->y(), contact->terrain().height(cop->x(), cop->y()));
        a.head = a.tail + scale * w.force;
        a.color = {0.95f, 0.50f, 0.10f};
        scene.overlay.arrows.push_back(a);
    }
    if (sample.zmp_valid) {
        SceneCylinder zmp;
        zmp.pose.translation() = Eigen::Vector3d(sample.zmp_world.x(), sample.zmp_world.y(),
                                                 contact->terrain().height(sample.zmp_world.x(), sample.zmp_world.y()) + 0.003);
        zmp.radius = 0.025;
        zmp.half_length = 0.003;
        zmp.color = {0.85f, 0.10f, 0.55f};
        scene.overlay.cylinders.push_back(zmp);
    }
    return scene;
}

}  // namespace hydroleg
