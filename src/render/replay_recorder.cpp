#include "hydroleg/render/replay_recorder.h"

#include "hydroleg/contact/zmp.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/util/strings.h"

#include <cmath>
#include <limits>

namespace hydroleg {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json rgb(const Rgb& c) { return {c.r, c.g, c.b}; }
nlohmann::json quat(const Eigen::Isometry3d& X) {
    const Eigen::Quaterniond q(X.linear());
    return {q.w(), q.x(), q.y(), q.z()};
}

nlohmann::json boxJson(const SceneBox& b) {
    return {{"p", vec(b.pose.translation())}, {"q", quat(b.pose)}, {"half", vec(b.half)}, {"color", rgb(b.color)}};
}

nlohmann::json layerJson(const SceneLayer& l) {
    nlohmann::json boxes = nlohmann::json::array(), cylinders = nlohmann::json::array(),
                   spheres = nlohmann::json::array(), lines = nlohmann::json::array();
    for (const SceneBox& b : l.boxes) boxes.push_back(boxJson(b));
    for (const SceneCylinder& c : l.cylinders)  // along its own z axis
        cylinders.push_back({{"p", vec(c.pose.translation())}, {"q", quat(c.pose)}, {"radius", c.radius},
                             {"half_length", c.half_length}, {"color", rgb(c.color)}});
    for (const SceneSphere& s : l.spheres)
        spheres.push_back({{"c", vec(s.center)}, {"radius", s.radius}, {"color", rgb(s.color)}});
    for (const SceneLine& ln : l.lines) lines.push_back({{"a", vec(ln.a)}, {"b", vec(ln.b)}, {"color", rgb(ln.color)}});
    return {{"boxes", boxes}, {"cylinders", cylinders}, {"spheres", spheres}, {"lines", lines}};
}

}  // namespace

std::vector<std::string> ReplayRecorder::header(const std::vector<BodyShapes>& bodies, std::size_t pushes) {
    std::vector<std::string> h{"time"};
    for (const BodyShapes& b : bodies)
        for (const char* c : {"x", "y", "z", "qw", "qx", "qy", "qz"}) h.push_back(b.link + "_" + c);
    for (const char* side : {"l", "r"}) {
        for (const char* c : {"cop_x", "cop_y", "cop_z", "force_x", "force_y", "force_z", "touch"})
            h.push_back(std::string(side) + "_" + c);
    }
    for (const char* c : {"zmp_x", "zmp_y", "zmp_z", "zmp_frame_x", "zmp_frame_y", "zmp_frame_yaw", "zmp_D"})
        h.push_back(c);
    for (std::size_t k = 0; k < pushes; ++k)
        for (const char* c : {"x", "y", "z", "fx", "fy", "fz"}) h.push_back("push" + std::to_string(k) + "_" + c);
    return h;
}

std::vector<ColumnInfo> ReplayRecorder::columns(const std::vector<BodyShapes>& bodies, std::size_t pushes) {
    std::vector<ColumnInfo> out;
    for (const std::string& name : header(bodies, pushes)) {
        const auto ends = [&](const std::string& tail) { return endsWith(name, tail); };
        ColumnInfo c{name, "m", ""};
        if (name == "time") c = {name, "s", "simulated time"};
        else if (ends("_qw") || ends("_qx") || ends("_qy") || ends("_qz")) c.unit = "1", c.meaning = "the body's orientation in the world, unit quaternion";
        else if (ends("_touch")) c.unit = "1", c.meaning = "bit k set: the sole's point k touches the floor";
        else if (ends("_yaw")) c.unit = "rad", c.meaning = "the ZMP frame's heading";
        else if (ends("_D")) c.meaning = "half the distance between the ankles";
        else if (name.find("force_") != std::string::npos || ends("_fx") || ends("_fy") || ends("_fz"))
            c.unit = "N", c.meaning = name.rfind("push", 0) == 0 ? "the push's force while it acts" : "the sole's ground reaction";
        else if (name.rfind("push", 0) == 0) c.meaning = "the push's point in the world";
        else if (name.find("cop_") != std::string::npos) c.meaning = "the sole's centre of pressure in the world";
        else if (name.find("zmp_frame") != std::string::npos) c.meaning = "the ZMP frame's origin in the world";
        else if (name.rfind("zmp_", 0) == 0) c.meaning = "the measured ZMP on the floor, in the world";
        else c.meaning = "the body's origin in the world";
        out.push_back(c);
    }
    return out;
}

nlohmann::json ReplayRecorder::sceneJson(const Humanoid& robot, const Scenario& sc,
                                         const std::vector<BodyShapes>& bodies) {
    const RobotModel& model = robot.model();
    nlohmann::json j;
    j["format"] = 1;
    j["scenario"] = sc.name;
    j["replay_hz"] = sc.output.replay_hz;
    j["ground"] = sc.support == Support::Ground;
    nlohmann::json list = nlohmann::json::array();
    for (const BodyShapes& b : bodies) {
        nlohmann::json e = layerJson(b.shapes);
        e["link"] = b.link;
        e["leg"] = b.leg;
        list.push_back(e);
    }
    j["bodies"] = list;
    j["pelvis"] = model.tree.root;
    j["feet"] = {"l_foot", "r_foot"};
    nlohmann::json sole = nlohmann::json::array();
    for (const Eigen::Vector3d& p : model.solePoints()) sole.push_back(vec(p));
    j["sole_points"] = sole;  // in each foot's frame; bit k of l_touch / r_touch is point k
    j["sole_centre"] = vec(model.soleCentre());
    j["sole_size_m"] = {model.feet.sole_length_m, model.feet.sole_width_m};
    j["force_scale_m_per_N"] = forceArrowScale(model.tree.totalMass() * model.gravity_mps2);
    nlohmann::json terrain = nlohmann::json::array();
    if (sc.support == Support::Ground)  // the slabs over 20 m square about the start
        for (const SceneBox& b : RobotSceneBuilder::terrainSlabs(sc.terrain, Eigen::Vector2d(0, 0), 10.0))
            terrain.push_back(boxJson(b));
    j["terrain_slabs"] = terrain;
    nlohmann::json pushes = nlohmann::json::array();
    for (const Push& p : sc.disturbances.pushes) pushes.push_back({{"body", p.body}, {"impulse_Ns", vec(pushImpulse(p))}});
    j["pushes"] = pushes;
    const CameraConfig& c = sc.output.render.camera;
    j["camera"] = {{"azimuth_deg", c.azimuth_deg}, {"elevation_deg", c.elevation_deg}, {"distance_m", c.distance_m},
                   {"fov_deg", c.fov_y_deg}, {"target_below_pelvis_m", c.target_below_pelvis_m}};
    return j;
}

ReplayRecorder::ReplayRecorder(const Humanoid& robot, const Scenario& sc, const std::string& out_dir,
                               RunFiles& files)
    : robot_(robot), hz_(sc.output.replay_hz) {
    const RobotSceneBuilder builder(robot, sc.output.render.camera);
    bodies_ = builder.bodyShapes();
    for (const BodyShapes& b : bodies_) mobilized_.push_back(&robot.body(b.link));
    writeFileAtomic(out_dir + "/scene.json", sceneJson(robot, sc, bodies_).dump(1) + "\n");
    const std::size_t pushes = robot.pushes() ? robot.pushes()->pushes().size() : 0;
    // chunks of 256 rows: 2.56 s at 100 Hz, what a SIGKILL may take from the replay at most
    poses_ = &files.table("poses", columns(bodies_, pushes), 256);
    row_.reserve(poses_->columns());
}

bool ReplayRecorder::onTick(const TickSample& s) {
    // Row k belongs to time k / hz; the tick that reaches it writes it.
    if (!s.state || s.time < rows_ / hz_ - 1e-9) return true;
    const SimTK::State& state = *s.state;
    row_.clear();
    row_.push_back(s.time);
    for (const SimTK::MobilizedBody* mb : mobilized_) {
        const SimTK::Transform& X = mb->getBodyTransform(state);
        const SimTK::Quaternion q = X.R().convertRotationToQuaternion();
        for (int k = 0; k < 3; ++k) row_.push_back(X.p()[k]);
        for (int k = 0; k < 4; ++k) row_.push_back(q[k]);
    }
    const GroundContactForce* contact = robot_.contact();
    const auto floorAt = [&](double x, double y) { return contact ? contact->terrain().height(x, y) : 0.0; };
    const std::vector<Eigen::Vector3d> sole = robot_.model().solePoints();
    for (int leg = 0; leg < 2; ++leg) {
        const FootWrench& w = s.soles[leg];
        const auto cop = contact ? zmpFromWrenches(w, FootWrench{}, 0.0, robot_.model().min_zmp_load_N)
                                 : std::optional<Eigen::Vector2d>{};
        if (cop) {
            row_.insert(row_.end(), {cop->x(), cop->y(), floorAt(cop->x(), cop->y()), w.force.x(), w.force.y(),
                                     w.force.z()});
        } else {
            row_.insert(row_.end(), {kNaN, kNaN, kNaN, kNaN, kNaN, kNaN});
        }
        double mask = 0;
        if (contact) {
            const SimTK::MobilizedBody& foot = robot_.foot(leg == 0);
            for (std::size_t k = 0; k < sole.size() && k < 30; ++k) {
                const SimTK::Vec3 p = foot.findStationLocationInGround(state, SimTK::Vec3(sole[k].x(), sole[k].y(), sole[k].z()));
                if (p[2] - floorAt(p[0], p[1]) <= 1e-4) mask += double(1L << k);  // as the frames' polygon
            }
        }
        row_.push_back(mask);
    }
    if (s.zmp_valid)
        row_.insert(row_.end(), {s.zmp_world.x(), s.zmp_world.y(), floorAt(s.zmp_world.x(), s.zmp_world.y())});
    else
        row_.insert(row_.end(), {kNaN, kNaN, kNaN});
    if (contact) {  // the ZMP frame (docs/architecture.md) from the ankles on the floor
        const Eigen::Vector2d mid = 0.5 * (s.foot_xy[0] + s.foot_xy[1]), across = s.foot_xy[0] - s.foot_xy[1];
        row_.insert(row_.end(), {mid.x(), mid.y(), std::atan2(-across.x(), across.y()), 0.5 * across.norm()});
    } else {
        row_.insert(row_.end(), {kNaN, kNaN, kNaN, kNaN});
    }
    if (const PushForce* pushes = robot_.pushes()) {
        for (const PushForce::Applied& a : pushes->pushes()) {
            const SimTK::Vec3 w = a.body.findStationLocationInGround(
                state, SimTK::Vec3(a.push.point.x(), a.push.point.y(), a.push.point.z()));
            const bool on = pushActive(a.push, s.time);
            row_.insert(row_.end(), {w[0], w[1], w[2], on ? a.push.force_N.x() : kNaN, on ? a.push.force_N.y() : kNaN,
                                     on ? a.push.force_N.z() : kNaN});
        }
    }
    ++rows_;
    poses_->writeRow(row_);  // throws WriteError, which ends the run with output_error
    return true;
}

}  // namespace hydroleg
