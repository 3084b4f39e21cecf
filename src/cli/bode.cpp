// hydroleg bode --joint NAME: the paper's Fig. 2 experiment on the simulated robot.
#include "commands.h"

#include "hydroleg/analysis/bode.h"
#include "hydroleg/analysis/frequency_response.h"
#include "hydroleg/model/control_config.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace fs = std::filesystem;

namespace hydroleg::cli {
namespace {

struct BodeArgs {
    std::string model_path = kDefaultModel, out_dir;
    BodeOptions opts;
    bool json = false;
};

int bodeCommand(const BodeArgs& a) {
    const ModelFile model = loadModelFile(a.model_path);
    const BodeResult r = runBode(model, a.opts);
    std::string out_dir = a.out_dir;
    if (out_dir.empty()) out_dir = (fs::path("renders") / ("bode_" + a.opts.joint)).string();
    const auto files = writeBodeOutputs(r, out_dir);
    if (a.json) {
        std::cout << bodeJson(r).dump(2) << "\n";
        return 0;
    }
    const Bode m = toBode(r.measured), p = toBode(r.paper), w = toBode(r.own);
    std::printf("Torque per valve command of %s (pelvis fixed, other joints held), vs the paper's %s model\n",
                r.joint.c_str(), r.paper_model.c_str());
    std::printf("  %9s  %9s %9s  %9s %9s  %7s %7s  %9s %9s  %9s\n", "f [Hz]", "sim dB", "sim deg",
                "paper dB", "paper deg", "d dB", "d deg", "own dB", "own deg", "|dθ| rad");
    for (size_t i = 0; i < r.frequency_hz.size(); ++i)
        std::printf("  %9.3f  %9.2f %9.1f  %9.2f %9.1f  %+7.2f %+7.1f  %9.2f %9.1f  %9.4f\n",
                    r.frequency_hz[i], m.magnitude_db[i], m.phase_deg[i], p.magnitude_db[i],
                    p.phase_deg[i], m.magnitude_db[i] - p.magnitude_db[i],
                    phaseDifferenceDeg(m.phase_deg[i], p.phase_deg[i]), w.magnitude_db[i],
                    w.phase_deg[i], r.excursion_rad[i]);
    for (const auto& f : files) std::printf("  wrote %s\n", f.c_str());
    return 0;
}

}  // namespace

Command addBodeCommand(CLI::App& app) {
    auto a = std::make_shared<BodeArgs>();
    auto* bode = app.add_subcommand("bode", "The paper's Fig. 2: a joint's torque response to a sine valve command");
    bode->add_option("--joint", a->opts.joint, "joint name, e.g. l_hip_pitch")->required();
    bode->add_option("--model", a->model_path, "model YAML")->capture_default_str();
    bode->add_option("--frequencies", a->opts.frequencies_hz, "frequencies [Hz] (default: 24 from 0.2 to 60, log-spaced)")
        ->check(positiveNumber());
    bode->add_option("--amplitude", a->opts.amplitude, "valve sine amplitude [D/A units]")
        ->check(positiveNumber())->capture_default_str();
    bode->add_option("--rate", a->opts.rate_hz, "valve update rate [Hz]")->check(finiteNumber(100.0, 100000.0))
        ->capture_default_str();
    bode->add_option("--threads", a->opts.threads, "parallel runs")->check(CLI::Range(1, 64))->capture_default_str();
    bode->add_option("--out", a->out_dir, "folder for bode.json and fig_bode.png (default renders/bode_<joint>/)");
    bode->add_flag("--json", a->json, "print JSON instead of the table");
    return {bode, [a] { return bodeCommand(*a); }};
}

}  // namespace hydroleg::cli
