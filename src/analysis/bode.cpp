#include "hydroleg/analysis/bode.h"
#include "hydroleg/io/file_write.h"

#include "hydroleg/control/controller.h"
#include "hydroleg/design/controller_factory.h"
#include "hydroleg/sim/controller_handler.h"
#include "hydroleg/io/external_tool.h"
#include "hydroleg/analysis/frequency_response.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/analysis/joint_report.h"
#include "hydroleg/io/yaml_check.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>

namespace hydroleg {

namespace {

int jointIndexOf(const std::string& name) {
    const auto& names = jointNames();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
        std::string all;
        for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
        throw InputError("--joint " + name + ": no such joint (joints: " + all + ")");
    }
    return static_cast<int>(it - names.begin());
}

/// The experiment's controller, through the controller seam: the sine on the tested joint's
/// valve, on the offset that holds its start torque, and eq. (5) holding the motion's targets
/// (the start posture) on the others.
class SineValveController final : public Controller {
public:
    SineValveController(int joint, double f_hz, double amplitude, double rate_hz,
                        const std::array<GainRow, kNumJoints>& hold_gains)
        : joint_(joint), f_hz_(f_hz), amplitude_(amplitude), rate_hz_(rate_hz), gains_(hold_gains) {}
    /// The valve offset the sine rides on (it holds the joint's start torque).
    void setHoldValve(double u) { u_hold_ = u; }

    void step(const ControlInput& in, ControlOutput& out) override {
        for (int i = 0; i < kNumJoints; ++i)
            out.valve[i] = i == joint_ ? u_hold_ + centredHoldSine(in.time, f_hz_, amplitude_, rate_hz_)
                                       : stateFeedback(gains_[i], in.target[i], in.angle[i], in.rate[i], in.torque[i]);
    }

private:
    int joint_;
    double f_hz_, amplitude_, rate_hz_, u_hold_ = 0;
    std::array<GainRow, kNumJoints> gains_;
};

/// The start posture, held.
class HoldMotion final : public Motion {
public:
    explicit HoldMotion(const std::array<double, kNumJoints>& q) { target_.q = q; }
    JointTargets targets(double) const override { return target_; }

private:
    JointTargets target_;
};

/// The tested joint's samples once the measurement window has begun.
class TorqueLog final : public TickObserver {
public:
    TorqueLog(int joint, double q0, double t_measure) : joint_(joint), q0_(q0), t_measure_(t_measure) {}
    bool onTick(const TickSample& s) override {
        if (s.time >= t_measure_ - 1e-12) {
            time.push_back(s.time);
            torque.push_back(s.tau[joint_]);
            excursion = std::max(excursion, std::abs(s.pos[joint_] - q0_));
        }
        return true;
    }
    std::vector<double> time, torque;
    double excursion = 0;

private:
    int joint_;
    double q0_, t_measure_;
};

struct OnePoint {
    std::complex<double> h;
    double excursion = 0;
};

OnePoint measureOne(const ModelFile& file, const BodeOptions& o, int joint, double f,
                    const JointModel& own) {
    const RobotModel& model = file.robot;
    const double period = 1.0 / f;
    // Settle at least 1 s and two periods, then measure a whole number of periods (≥ 1 s).
    const double t_measure = std::max(1.0, 2 * period);
    const double n_periods = std::max(4.0, std::ceil(1.0 * f));
    const double t_end = t_measure + n_periods * period;

    Humanoid robot(model, Support::FixedPelvis, 1.0);
    std::array<double, kNumJoints> q0{};
    for (int i = 0; i < kNumJoints; ++i) q0[i] = model.standardAngle(jointNames()[i]);
    const ControlPlan plan = makeControlPlan(file.control, GainMode::Low, false);
    std::array<GainRow, kNumJoints> hold{};
    for (int i = 0; i < kNumJoints; ++i) hold[i] = plan.gains[i].row(GainMode::Low);

    const NominalHumanoid nominal(model, Support::FixedPelvis, 1.0);
    const HoldMotion motion(q0);
    TorqueLog log(joint, q0[joint], t_measure);
    auto sine = std::make_unique<SineValveController>(joint, f, o.amplitude, o.rate_hz, hold);
    SineValveController& controller = *sine;
    auto* handler = new JointControllerHandler(robot, nominal, motion, std::move(sine), o.rate_hz, 0.0, &log);
    robot.system().addEventHandler(handler);
    robot.system().realizeTopology();
    SimTK::State s = robot.makeState(q0);  // actuators at the standard posture's holding torques
    const ActuatedJoint& act = robot.actuator(joint);
    const double tau0 = act.getTorque(s);
    const ActuatorParams& p = act.params();
    controller.setHoldValve(p.b * tau0 / p.c);  // the valve that keeps τ₀ against the leak
    // Start on the own linear model's steady-state orbit: x(0) = Im(A·(jωI − A)⁻¹B).
    const std::complex<double> jw(0, 2 * M_PI * f);
    const Eigen::Matrix3cd M = jw * Eigen::Matrix3cd::Identity() - own.A.cast<std::complex<double>>();
    const Eigen::Vector3cd xs = o.amplitude * M.partialPivLu().solve(own.B.cast<std::complex<double>>());
    s.updQ()[robot.jointBody(joint).getFirstQIndex(s)] += xs(0).imag();
    s.updU()[robot.jointBody(joint).getFirstUIndex(s)] = xs(1).imag();
    act.setTorque(s, tau0 + xs(2).imag());
    handler->update(s);

    SimTK::RungeKutta3Integrator integ(robot.system());
    integ.setAccuracy(1e-4);
    integ.setMaximumStepSize(1.0 / o.rate_hz);
    SimTK::TimeStepper stepper(robot.system(), integ);
    stepper.initialize(s);
    stepper.stepTo(t_end - 0.5 / o.rate_hz);

    return {heldSineResponse(log.time, log.torque, f, o.amplitude, o.rate_hz), log.excursion};
}

nlohmann::json bodeBlock(const std::vector<std::complex<double>>& h) {
    const Bode b = toBode(h);
    return {{"magnitude_db", b.magnitude_db}, {"phase_deg", b.phase_deg}};
}

}  // namespace

BodeResult runBode(const ModelFile& file, const BodeOptions& o) {
    const RobotModel& model = file.robot;
    const int joint = jointIndexOf(o.joint);
    if (!(o.amplitude > 0) || !(o.rate_hz >= 100)) throw InputError("bode: amplitude must be > 0 and rate >= 100 Hz");
    BodeResult r;
    r.joint = o.joint;
    r.frequency_hz = o.frequencies_hz.empty() ? logSpace(0.2, 60, 24) : o.frequencies_hz;
    for (double f : r.frequency_hz)
        if (!(f > 0) || f > 0.25 * o.rate_hz)
            throw InputError("bode: frequency " + std::to_string(f) + " Hz must be in (0, rate/4]");
    r.paper_model = model.group(o.joint).paper_model;
    const JointModel& paper = model.paper_models.at(r.paper_model);
    const JointCalibration cal = calibrateJoints(model)[joint];
    const JointModel own = ownJointModel(cal, model.joint_damping, model.actuator(o.joint));
    const Eigen::RowVector3d C(0, 0, 1);

    std::vector<std::future<OnePoint>> pending;
    std::vector<OnePoint> points(r.frequency_hz.size());
    size_t next = 0;
    while (next < r.frequency_hz.size() || !pending.empty()) {
        while (next < r.frequency_hz.size() && static_cast<int>(pending.size()) < std::max(1, o.threads)) {
            const double f = r.frequency_hz[next++];
            pending.push_back(std::async(std::launch::async, measureOne, std::cref(file), std::cref(o), joint, f, std::cref(own)));
        }
        points[next - pending.size()] = pending.front().get();
        pending.erase(pending.begin());
    }
    for (size_t i = 0; i < r.frequency_hz.size(); ++i) {
        const double f = r.frequency_hz[i];
        r.measured.push_back(points[i].h);
        r.excursion_rad.push_back(points[i].excursion);
        r.paper.push_back(stateSpaceResponse(paper.A, paper.B, C, f));
        r.own.push_back(stateSpaceResponse(own.A, own.B, C, f));
    }
    r.fine_hz = logSpace(r.frequency_hz.front(), r.frequency_hz.back(), 300);
    for (double f : r.fine_hz) {
        r.fine_paper.push_back(stateSpaceResponse(paper.A, paper.B, C, f));
        r.fine_own.push_back(stateSpaceResponse(own.A, own.B, C, f));
    }
    return r;
}

nlohmann::json bodeJson(const BodeResult& r) {
    nlohmann::json j = bodeBlock(r.measured);
    j["joint"] = r.joint;
    j["frequency_hz"] = r.frequency_hz;
    j["excursion_rad"] = r.excursion_rad;
    j["model"] = bodeBlock(r.paper);
    j["model"]["name"] = "paper eq. (1)/(4): " + r.paper_model;
    j["own_model"] = bodeBlock(r.own);
    j["own_model"]["name"] = "our robot's inertia and gravity stiffness in eq. (2)'s form";
    return j;
}

std::vector<std::string> writeBodeOutputs(const BodeResult& r, const std::string& dir) {
    namespace fs = std::filesystem;
    fs::create_directories(dir);
    std::vector<std::string> files;
    const std::string json_path = (fs::path(dir) / "bode.json").string();
    {
        writeFileAtomic(json_path, bodeJson(r).dump(2) + "\n");
    }
    files.push_back(json_path);
    const Bode m = toBode(r.measured), p = toBode(r.paper), w = toBode(r.own);
    const std::string dat = (fs::path(dir) / "bode.dat").string();
    {
        std::ostringstream out;
        out << "# f_hz  sim_db  sim_deg  paper_db  paper_deg  own_db  own_deg\n";
        for (size_t i = 0; i < r.frequency_hz.size(); ++i)
            out << r.frequency_hz[i] << " " << m.magnitude_db[i] << " " << m.phase_deg[i] << " "
                << p.magnitude_db[i] << " " << p.phase_deg[i] << " " << w.magnitude_db[i] << " "
                << w.phase_deg[i] << "\n";
        writeFileAtomic(dat, out.str());
    }
    // The models as smooth curves on a fine grid.
    const std::string curve = (fs::path(dir) / "bode_models.dat").string();
    {
        const Bode fp = toBode(r.fine_paper), fw = toBode(r.fine_own);
        std::ostringstream out;
        out << "# f_hz  paper_db  paper_deg  own_db  own_deg\n";
        for (size_t i = 0; i < r.fine_hz.size(); ++i)
            out << r.fine_hz[i] << " " << fp.magnitude_db[i] << " " << fp.phase_deg[i] << " "
                << fw.magnitude_db[i] << " " << fw.phase_deg[i] << "\n";
        writeFileAtomic(curve, out.str());
    }
    if (!findExecutable("gnuplot")) return files;  // the JSON is the result; the figure is extra
    const std::string png = (fs::path(dir) / "fig_bode.png").string();
    const std::string gp_path = (fs::path(dir) / "bode.gp").string();
    {
        std::ostringstream gp;
        gp << "set terminal pngcairo noenhanced size 900,700 font 'DejaVu Sans,9'\n"
           << "set output '" << png << "'\nset logscale x\nset grid lc rgb '#dddddd'\n"
           << "set multiplot layout 2,1 title '" << r.joint
           << ": torque per valve command (Fig. 2 analog), pelvis fixed, other joints held'\n"
           << "set ylabel 'magnitude [dB, N m per D/A unit]'\nset key bottom left\n"
           << "plot '" << curve << "' using 1:2 with lines lw 2 lc rgb '#999999' title 'paper model (eq. 1)', "
           << "'' using 1:4 with lines dt 2 lw 1.5 lc rgb '#2ca02c' title 'own linear model', "
           << "'" << dat << "' using 1:2 with points pt 7 ps 1 lc rgb '#1f77b4' title 'simulation'\n"
           << "set ylabel 'phase [deg]'\nset xlabel 'frequency [Hz]'\n"
           << "plot '" << curve << "' using 1:3 with lines lw 2 lc rgb '#999999' title 'paper model (eq. 1)', "
           << "'' using 1:5 with lines dt 2 lw 1.5 lc rgb '#2ca02c' title 'own linear model', "
           << "'" << dat << "' using 1:3 with points pt 7 ps 1 lc rgb '#1f77b4' title 'simulation'\n"
           << "unset multiplot\n";
        writeFileAtomic(gp_path, gp.str());
    }
    const ToolResult t = runTool({"gnuplot", gp_path});
    if (t.exit_code != 0) throw std::runtime_error("gnuplot failed on " + gp_path + ":\n" + t.output);
    files.push_back(png);
    return files;
}

}  // namespace hydroleg
