#include "hydroleg/analysis/zmp_identify.h"
#include "hydroleg/io/run_files.h"
#include "hydroleg/io/file_write.h"

#include "hydroleg/io/csv_table.h"
#include "hydroleg/analysis/ringdown.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/io/yaml_check.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace hydroleg {

ZmpIdentification identifyZmpPendulum(const Scenario& sc, const ModelFile& file,
                                      const std::string& out_dir) {
    const RobotModel& model = file.robot;
    if (sc.motion.kind != MotionKind::PelvisStep)
        throw InputError(sc.file, "zmp-identify needs a scenario with motion type pelvis_step");
    if (sc.plant.any())
        refuseScenarioKey(sc, "plant", "zmp-identify fits the nominal model's pendulum, and --write keeps it in the model "
                                       "file; a plant: block would fit the mismatched plant instead: remove it");
    Scenario run = sc;
    run.output.render.enabled = false;
    RunOptions opts;
    opts.out_dir = out_dir;
    opts.progress = false;
    const RunSummary summary = runScenario(run, file, opts);
    if (summary.fell) throw std::runtime_error("zmp-identify: the robot fell during the pelvis step");

    // The robot's mass centre height in the stance the step starts from.
    PendulumParams known;
    known.gravity_mps2 = model.gravity_mps2;
    known.mass_kg = model.tree.totalMass();
    {
        Humanoid robot(model, Support::Ground, 0);
        robot.system().realizeTopology();
        const PelvisStepMotion motion(run.motion.pelvis_step, model.legGeometry(true), model.legGeometry(false));
        SimTK::State s = robot.makeStandingState(motion.targets(0).q);
        robot.system().realize(s, SimTK::Stage::Position);
        known.com_height_m = robot.matter().calcSystemMassCenterLocationInGround(s)[2];
    }

    const CsvTable csv = readRunTable(out_dir, "trajectory");
    const auto& t = csv.at("time");
    const auto& y = csv.at("pelvis_cmd_y");
    const auto& p = csv.at("sensed_zmp_y");  // what the robot's sole sensors give, not the plant's truth
    std::vector<double> ts, ys, ps;
    for (size_t k = 0; k < t.size(); ++k)
        if (t[k] >= sc.settle_s - 1e-9 && std::isfinite(p[k])) {
            ts.push_back(t[k]);
            ys.push_back(y[k]);
            ps.push_back(p[k]);
        }
    if (ts.size() < 100) throw std::runtime_error("zmp-identify: too few samples with a ZMP");
    // Measure from the settled stance: subtract the ZMP's offset before the step.
    double p0 = 0;
    int n0 = 0;
    for (size_t k = 0; k < ts.size() && ts[k] < sc.settle_s + sc.motion.pelvis_step.start_s; ++k, ++n0) p0 += ps[k];
    if (n0 > 0) p0 /= n0;
    for (double& v : ps) v -= p0;

    ZmpIdentification id;
    id.fit = fitPendulum(known, ts, ys, ps);
    const PendulumParams& f = id.fit.params;
    const double I = f.mass_kg * f.com_height_m * f.com_height_m;
    const double kn = f.stiffness_Nm_per_rad - f.mass_kg * f.gravity_mps2 * f.com_height_m;
    id.natural_frequency_hz = std::sqrt(kn / I) / (2 * M_PI);
    id.damping_ratio = f.damping_Nms_per_rad / (2 * std::sqrt(kn * I));
    id.samples = static_cast<int>(ts.size());
    id.out_dir = out_dir;
    // the measured ringing itself, after the step has ended (independent of the fit)
    id.ringing = measureRingDown(ts, ps, sc.settle_s + sc.motion.pelvis_step.start_s + sc.motion.pelvis_step.transition_s);
    return id;
}

void writeZmpPendulum(const std::string& model_file, const PendulumParams& p, const std::string& source) {
    std::ifstream in(model_file);
    if (!in) throw InputError(model_file, "cannot read");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    in.close();
    char buf[512];
    std::vector<std::string> block = {
        "# The lateral inverted pendulum of the ZMP controller (IV.D): mass, mass-centre height,",
        "# the flexible joint's spring and damper, and the share of the mass moving with the pelvis.",
        "zmp_pendulum:"};
    std::snprintf(buf, sizeof buf, "  mass_kg: %.6g", p.mass_kg);
    block.push_back(buf);
    std::snprintf(buf, sizeof buf, "  com_height_m: %.6g", p.com_height_m);
    block.push_back(buf);
    std::snprintf(buf, sizeof buf, "  stiffness_Nm_per_rad: %.6g", p.stiffness_Nm_per_rad);
    block.push_back(buf);
    std::snprintf(buf, sizeof buf, "  damping_Nms_per_rad: %.6g", p.damping_Nms_per_rad);
    block.push_back(buf);
    std::snprintf(buf, sizeof buf, "  pelvis_share: %.6g", p.pelvis_share);
    block.push_back(buf);
    std::string quoted = "\"";
    for (char c : source) quoted += c == '"' ? std::string("\\\"") : std::string(1, c);
    block.push_back("  source: " + quoted + "\"");

    // Replace the old block (its comment lines just above it, its key, its indented lines).
    std::vector<std::string> out;
    bool replaced = false;
    for (size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].rfind("zmp_pendulum:", 0) == 0) {
            while (!out.empty() && out.back().rfind("# ", 0) == 0 &&
                   (out.back().find("pendulum") != std::string::npos || out.back().find("pelvis.") != std::string::npos))
                out.pop_back();
            out.insert(out.end(), block.begin(), block.end());
            while (i + 1 < lines.size() && (lines[i + 1].rfind("  ", 0) == 0)) ++i;
            replaced = true;
            continue;
        }
        out.push_back(lines[i]);
    }
    if (!replaced) {
        if (!out.empty() && !out.back().empty()) out.push_back("");
        out.insert(out.end(), block.begin(), block.end());
    }
    std::string text;
    for (const auto& l : out) text += l + "\n";
    writeFileAtomic(model_file, text);  // the model stays whole if the write fails
}

}  // namespace hydroleg
