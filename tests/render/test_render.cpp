// Rendering: the camera maths, the OSMesa renderer against that maths, PNG files, the robot's
// scene at a standing tick, and frames that leave a run's trajectory untouched.
#include "hydroleg/design/controller_factory.h"
#include "hydroleg/sim/controller_handler.h"
#include "hydroleg/render/frame_recorder.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/render/image.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/render/offscreen_renderer.h"
#include "hydroleg/render/robot_scene.h"
#include "hydroleg/render/scene.h"
#include "hydroleg/run/simulation.h"

#include "test_files.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace hydroleg;
namespace fs = std::filesystem;

using test::slurp;

namespace {
using hydroleg::test::kSource;


bool isColor(const std::uint8_t* p, const Rgb& c, int tol) {
    return std::abs(p[0] - c.r * 255) <= tol && std::abs(p[1] - c.g * 255) <= tol &&
           std::abs(p[2] - c.b * 255) <= tol;
}
}  // namespace

TEST_CASE("camera: the target projects to the image centre, left/right and behind are right") {
    Camera cam;
    cam.target = Eigen::Vector3d(0.3, -0.2, 0.7);
    cam.azimuth_deg = 30;
    cam.elevation_deg = 20;
    cam.distance_m = 3;
    const PixelPoint c = projectToPixel(cam, 640, 480, cam.target);
    CHECK(c.in_front);
    CHECK_REL(c.xy.x(), 320, 1e-9);
    CHECK_REL(c.xy.y(), 240, 1e-9);
    CHECK((cam.eye() - cam.target).norm() == doctest::Approx(3));
    // A point above the target is higher in the image (smaller y); one along the camera's
    // right vector is further right.
    CHECK(projectToPixel(cam, 640, 480, cam.target + Eigen::Vector3d(0, 0, 0.2)).xy.y() < 240);
    const Eigen::Vector3d f = (cam.target - cam.eye()).normalized();
    const Eigen::Vector3d right = f.cross(Eigen::Vector3d::UnitZ()).normalized();
    CHECK(projectToPixel(cam, 640, 480, cam.target + 0.2 * right).xy.x() > 320);
    // Half the vertical field of view up from the axis is the top edge of the image.
    const Eigen::Vector3d up = right.cross(f);
    const double h = 3 * std::tan(0.5 * cam.fov_y_deg * M_PI / 180);
    CHECK(projectToPixel(cam, 640, 480, cam.target + h * up).xy.y() == doctest::Approx(0).scale(1));
    CHECK_FALSE(projectToPixel(cam, 640, 480, cam.eye() - f).in_front);
}

TEST_CASE("convex hull of plan points: the corners, counter-clockwise, inner points dropped") {
    const std::vector<Eigen::Vector2d> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}, {0.2, 0.7}};
    const auto hull = convexHull(pts);
    REQUIRE(hull.size() == 4);
    double area = 0;
    for (size_t i = 0; i < hull.size(); ++i) {
        const auto& a = hull[i];
        const auto& b = hull[(i + 1) % hull.size()];
        area += a.x() * b.y() - b.x() * a.y();
    }
    CHECK(0.5 * area == doctest::Approx(1.0));  // positive: counter-clockwise
    CHECK(convexHull({{0, 0}, {1, 1}}).size() == 2);
}

TEST_CASE("gain-mode colours: low, middle and high at -1, 0, +1, continuous between") {
    const Rgb lo = gainModeColor(-1), mid = gainModeColor(0), hi = gainModeColor(1);
    CHECK(lo.b > lo.r);
    CHECK(mid.g > mid.r);
    CHECK(hi.r > hi.b);
    const Rgb a = gainModeColor(-1e-9), b = gainModeColor(1e-9);
    CHECK(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) < 1e-6);
    CHECK(gainModeColor(0.5).r == doctest::Approx(0.5 * (mid.r + hi.r)));
}

TEST_CASE("PNG writer and reader round-trip every byte") {
    RgbImage img(37, 21);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            std::uint8_t* p = img.at(x, y);
            p[0] = static_cast<std::uint8_t>(7 * x + y);
            p[1] = static_cast<std::uint8_t>(13 * y);
            p[2] = static_cast<std::uint8_t>(x * y);
        }
    const fs::path d = test::scratchDir("render_png");
    writePng((d / "a.png").string(), img);
    const RgbImage back = readPng((d / "a.png").string());
    CHECK(back.width == 37);
    CHECK(back.height == 21);
    CHECK(back.pixels == img.pixels);
    CHECK_THROWS_AS(readPng((d / "missing.png").string()), ImageError);
    CHECK_THROWS_AS(writePng("/proc/hydroleg/x.png", img), WriteError);
    fs::remove_all(d);
}

TEST_CASE("renderer: a box is drawn where the camera projection puts it, the rest is background") {
    Scene sc;
    sc.ground = false;
    sc.camera.target = Eigen::Vector3d(0, 0, 0.5);
    sc.camera.azimuth_deg = -40;
    sc.camera.elevation_deg = 15;
    sc.camera.distance_m = 3;
    SceneBox box;
    box.pose.translation() = Eigen::Vector3d(0.3, 0.4, 0.8);  // off-centre on purpose
    box.half = Eigen::Vector3d(0.05, 0.05, 0.05);
    box.color = {0.9f, 0.1f, 0.1f};
    sc.world.boxes.push_back(box);
    OffscreenRenderer r(160, 120);
    const RgbImage img = r.render(sc);
    REQUIRE(img.width == 160);
    REQUIRE(img.height == 120);
    double sx = 0, sy = 0;
    int n = 0, background = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.at(x, y);
            if (p[0] > 60 && p[0] > 2 * p[1] + 10 && p[0] > 2 * p[2] + 10) {  // shaded red
                sx += x + 0.5;
                sy += y + 0.5;
                ++n;
            }
            if (isColor(p, sc.background, 1)) ++background;
        }
    REQUIRE(n > 10);  // not blank
    const PixelPoint c = projectToPixel(sc.camera, 160, 120, box.pose.translation());
    CHECK(std::abs(sx / n - c.xy.x()) < 1.5);
    CHECK(std::abs(sy / n - c.xy.y()) < 1.5);
    // The box's projected size: about 0.1 m at ~3 m with a 40° field of view over 120 rows.
    const double px_per_m = 120 / (2 * 3 * std::tan(20 * M_PI / 180));
    CHECK(n < 4 * std::pow(0.1 * px_per_m * 1.6, 2));
    CHECK(background + n >= img.width * img.height - 4 * std::sqrt(double(n)) * 4);
}

namespace {

/// The scene of `robot` standing still, the high gains fixed, at its first tick; and that tick's state.
std::pair<Scene, SimTK::State> standingScene(const ModelFile& file, Humanoid& robot) {
    const RobotModel& model = file.robot;
    const NominalHumanoid nominal(model, Support::Ground, 0);
    PelvisMotionParams still;
    still.peak_to_peak_m = 0;
    const PelvisMotion motion(still, model.legGeometry(true), model.legGeometry(false));
    const ControlPlan plan = makeControlPlan(file.control, GainMode::High, false);
    struct Capture : TickObserver {
        const RobotSceneBuilder* builder = nullptr;
        Scene scene;
        bool onTick(const TickSample& s) override {
            scene = builder->build(s);
            return true;
        }
    } capture;
    auto* handler = new JointControllerHandler(robot, nominal, motion, makeController(plan, file, 1000), 1000, 0, &capture);
    robot.system().addEventHandler(handler);
    robot.system().realizeTopology();
    const RobotSceneBuilder builder(robot, CameraConfig{});
    capture.builder = &builder;
    SimTK::State s = robot.makeStandingState(motion.targets(0).q);
    handler->update(s);
    return {capture.scene, s};
}

}  // namespace

TEST_CASE("the robot's scene at a standing tick: its links, legs coloured by mode, the overlays") {
    const ModelFile file = loadModelFile(kSource + "/models/hydroleg_humanoid.yaml");
    const RobotModel& model = file.robot;
    Humanoid robot(model, Support::Ground, 0);
    const Scene sc = standingScene(file, robot).first;

    int boxes = 0;
    for (const UrdfLink& l : model.tree.links) boxes += l.has_box;
    CHECK(sc.world.boxes.size() == static_cast<size_t>(boxes));
    CHECK(sc.world.spheres.size() == model.tree.links.size() - boxes);
    // Fixed high mode: every leg link is high-mode red, the pelvis keeps its own grey.
    const Rgb hi = gainModeColor(1);
    int red = 0;
    for (const auto& b : sc.world.boxes) red += b.color.r == hi.r && b.color.g == hi.g;
    CHECK(red == boxes - 1);
    // Both soles flat on the ground: the support polygon spans both feet (0.30 m long, from the
    // outer edge of one sole to the other's), and the two force arrows add up to the weight.
    REQUIRE(sc.overlay.polygons.size() == 1);
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
    for (const auto& p : sc.overlay.polygons[0].points) {
        xmin = std::min(xmin, p.x()); xmax = std::max(xmax, p.x());
        ymin = std::min(ymin, p.y()); ymax = std::max(ymax, p.y());
    }
    CHECK_REL(xmax - xmin, model.feet.sole_length_m, 1e-3);
    CHECK(ymax - ymin > 2 * model.feet.sole_width_m);
    REQUIRE(sc.overlay.arrows.size() == 2);
    const double weight = model.tree.totalMass() * model.gravity_mps2;
    double fz = 0;
    for (const auto& a : sc.overlay.arrows) fz += (a.head - a.tail).z() / forceArrowScale(weight);
    CHECK_REL(fz, weight, 0.02);
    CHECK(sc.overlay.cylinders.size() == 1);  // the ZMP marker
    CHECK(std::abs(sc.overlay.cylinders[0].pose.translation().y()) < 0.01);  // between the feet
}

TEST_CASE("the scene draws the terrain and an active push: a floor 1 cm up under the robot, a red arrow onto the pelvis") {
    const ModelFile file = loadModelFile(kSource + "/models/hydroleg_humanoid.yaml");
    const RobotModel& model = file.robot;
    Terrain floor;
    floor.steps.push_back({-10.0, 0.01});
    Push push;
    push.force_N = Eigen::Vector3d(0, 300, 0);
    push.start_s = 0;
    push.duration_s = 0.1;
    Humanoid robot(model, Support::Ground, 0, floor, {push});
    const auto [sc, s] = standingScene(file, robot);
    int boxes = 0;
    for (const UrdfLink& l : model.tree.links) boxes += l.has_box;
    REQUIRE(sc.world.boxes.size() == static_cast<size_t>(boxes) + 1);  // the raised floor's slab
    CHECK_ABS(sc.world.boxes.back().pose.translation().z(), 0.012, 1e-12);
    REQUIRE(sc.overlay.polygons.size() == 1);  // the soles on the raised floor still count as down
    CHECK_ABS(sc.overlay.polygons[0].points[0].z(), 0.011, 1e-12);
    REQUIRE(sc.overlay.arrows.size() == 3);  // two sole forces and the push
    const SceneArrow& p = sc.overlay.arrows[0];
    CHECK(p.color.r > 0.8f);
    CHECK((p.head - p.tail).normalized().y() > 0.999);  // along the push, onto the pelvis
    SimTK::State at = s;
    robot.system().realize(at, SimTK::Stage::Position);
    const SimTK::Vec3 pelvis = robot.pelvis().getBodyOriginLocation(at);
    CHECK_ABS((p.head - Eigen::Vector3d(pelvis[0], pelvis[1], pelvis[2])).norm(), 0.0, 1e-12);
}

TEST_CASE("frames: drawn at the scenario's rate, and the CSV is byte-identical with them off") {
    Scenario sc = loadScenario(kSource + "/scenarios/side_to_side_switching.yaml");
    const ModelFile model = loadModelFile(sc.model_file);
    RunOptions o;
    o.progress = false;
    o.duration_override = 0.3;
    const fs::path on = test::scratchDir("render_on"), off = test::scratchDir("render_off");
    sc.output.render.enabled = true;
    sc.output.render.fps = 20;
    sc.output.render.width = 80;
    sc.output.render.height = 60;
    o.out_dir = on.string();
    const RunSummary with = runScenario(sc, model, o);
    sc.output.render.enabled = false;
    o.out_dir = off.string();
    const RunSummary without = runScenario(sc, model, o);
    CHECK(with.frames == 6);  // t = 0, 0.05, …, 0.25 (the last tick is t = 0.299)
    CHECK(without.frames == 0);
    CHECK(fs::exists(on / "frame_00001.png"));
    CHECK(fs::exists(on / "frame_00006.png"));
    CHECK_FALSE(fs::exists(on / "frame_00007.png"));
    CHECK_FALSE(fs::exists(off / "frame_00001.png"));
    const RgbImage f = readPng((on / "frame_00006.png").string());
    CHECK(f.width == 80);
    int distinct = 0;
    for (int x = 0; x < f.width; ++x) distinct += f.at(x, f.height / 2)[0] != f.at(0, 0)[0];
    CHECK(distinct > 3);
    const std::string a = slurp(on / "trajectory.csv");
    CHECK(a.size() > 10000);
    CHECK(a == slurp(off / "trajectory.csv"));
    fs::remove_all(on);
    fs::remove_all(off);
}
