// hydroleg zmp-identify SCENARIO: the ZMP controller's pendulum fitted to a pelvis step.
#include "commands.h"

#include "hydroleg/analysis/zmp_identify.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/sim/scenario.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <filesystem>
#include <memory>
#include <string>

namespace fs = std::filesystem;

namespace hydroleg::cli {
namespace {

struct IdentifyArgs {
    std::string scenario_path;
    bool write = false, json = false;
};

int zmpIdentifyCommand(const IdentifyArgs& a) {
    const Scenario sc = loadScenario(a.scenario_path);
    const ModelFile model = loadModelFile(sc.model_file);
    const std::string out = (fs::path("renders") / sc.name).string();
    fs::create_directories(out);
    const ZmpIdentification id = identifyZmpPendulum(sc, model, out);
    const PendulumParams& p = id.fit.params;
    const RingDown& r = id.ringing;
    if (a.json) {
        const nlohmann::json j = {{"stiffness_Nm_per_rad", p.stiffness_Nm_per_rad},
                                  {"damping_Nms_per_rad", p.damping_Nms_per_rad},
                                  {"alpha", p.pelvis_share},
                                  {"frequency_hz", id.natural_frequency_hz},
                                  {"damping_ratio", id.damping_ratio},
                                  {"fit_rms_m", id.fit.rms_error_m},
                                  {"ringing", {{"early_peak_to_peak_m", r.early_peak_to_peak},
                                               {"late_peak_to_peak_m", r.late_peak_to_peak},
                                               {"frequency_hz", r.frequency_hz},
                                               {"damping_ratio", r.damping_ratio}}}};
        std::cout << j.dump(2) << "\n";
    } else {
        std::printf("Pendulum of the ZMP controller, fitted to the ZMP's response to a %.3f m pelvis step\n",
                    sc.motion.pelvis_step.step_y_m);
        std::printf("  mass %.3f kg, mass-centre height %.4f m (Simbody, standing)\n", p.mass_kg, p.com_height_m);
        std::printf("  spring K = %.6g N·m/rad (m·g·h = %.1f), damper c = %.4g N·m·s/rad, pelvis share α = %.4f\n",
                    p.stiffness_Nm_per_rad, p.mass_kg * p.gravity_mps2 * p.com_height_m, p.damping_Nms_per_rad,
                    p.pelvis_share);
        std::printf("  lean mode %.3f Hz, damping ratio %.3f; fit rms %.3g m over %d samples (%s/trajectory.csv)\n",
                    id.natural_frequency_hz, id.damping_ratio, id.fit.rms_error_m, id.samples, out.c_str());
        std::printf("  measured ringing after the step: %.1f mm p-p in 0-0.5 s, %.1f mm in 1.0-1.5 s, %.2f Hz, "
                    "damping ratio %.3f from the decay\n",
                    1e3 * r.early_peak_to_peak, 1e3 * r.late_peak_to_peak, r.frequency_hz, r.damping_ratio);
    }
    if (a.write) {
        char src[256];
        std::snprintf(src, sizeof src, "hydroleg zmp-identify %s --write: fit rms %.3g m, lean mode %.3f Hz, damping ratio %.3f",
                      a.scenario_path.c_str(), id.fit.rms_error_m, id.natural_frequency_hz, id.damping_ratio);
        writeZmpPendulum(model.robot.file, p, src);
        std::fprintf(a.json ? stderr : stdout, "  wrote zmp_pendulum into %s\n", model.robot.file.c_str());
    }
    return 0;
}

}  // namespace

Command addZmpIdentifyCommand(CLI::App& app) {
    auto a = std::make_shared<IdentifyArgs>();
    auto* ident = app.add_subcommand("zmp-identify", "Identify the ZMP controller's pendulum from a pelvis_step scenario");
    ident->add_option("scenario", a->scenario_path, "a scenario with motion type pelvis_step")->required();
    ident->add_flag("--write", a->write, "write the zmp_pendulum block into the model YAML");
    ident->add_flag("--json", a->json, "print the fit and the measured ringing as JSON");
    return {ident, [a] { return zmpIdentifyCommand(*a); }};
}

}  // namespace hydroleg::cli
