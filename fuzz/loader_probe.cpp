#include "loader_probe.h"

#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/run/summary.h"
#include "hydroleg/sim/scenario.h"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace hydroleg::fuzz {
namespace {

void writeFile(const fs::path& p, const std::uint8_t* data, std::size_t size) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) throw std::runtime_error(p.string() + ": cannot write the fuzz input");
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// What `hydroleg run` derives from a model right after loading it (cheap, pure parts only).
void useModel(const ModelFile& file) {
    const RobotModel& m = file.robot;
    (void)m.legGeometry(true);
    (void)m.legGeometry(false);
    (void)m.solePoints();
    (void)m.soleSensor();
    for (const std::string& name : jointNames()) {
        (void)m.actuator(name);
        (void)m.group(name);
        (void)file.control.gains(name);
        (void)m.standardAngle(name);
    }
}

}  // namespace

const char* inputName(Input which) {
    switch (which) {
        case Input::Scenario: return "scenario";
        case Input::Model: return "model";
        case Input::Urdf: return "urdf";
    }
    return "?";
}

Sandbox::Sandbox(const fs::path& source_dir)
    : root_(fs::temp_directory_path() / ("hydroleg_fuzz_" + std::to_string(::getpid()))) {
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenarios");
    fs::copy(source_dir / "models", root_ / "models", fs::copy_options::recursive);
    // the model file that names the fuzzed URDF
    std::string model = readFile(root_ / "models" / "hydroleg_humanoid.yaml");
    const std::string from = "urdf: hydroleg_humanoid.urdf";
    const auto at = model.find(from);
    if (at == std::string::npos) throw std::runtime_error("the shipped model no longer names its URDF as '" + from + "'");
    model.replace(at, from.size(), "urdf: input.urdf");
    std::ofstream out(root_ / "models" / "with_input_urdf.yaml");
    out << model;
    if (!out.flush()) throw std::runtime_error((root_ / "models").string() + ": cannot write the sandbox");
}

Sandbox::~Sandbox() {
    std::error_code ec;
    fs::remove_all(root_, ec);
}

bool Sandbox::probe(Input which, const std::uint8_t* data, std::size_t size) {
    refusal_.clear();
    ran_ = false;
    try {
        switch (which) {
            case Input::Scenario: {
                const fs::path p = root_ / "scenarios" / "input.yaml";
                writeFile(p, data, size);
                Scenario sc = loadScenario(p.string());
                // follow the scenario into a model only inside the sandbox (not a system file)
                const fs::path model = fs::weakly_canonical(sc.model_file);
                const fs::path models = fs::weakly_canonical(root_ / "models");
                if (model.parent_path() == models && model.extension() == ".yaml" &&
                    model.filename() != "paper_results.yaml") {
                    const ModelFile m = loadModelFile(sc.model_file);
                    if (sc.ground.any()) (void)withGround(m.robot, sc);
                    if (!sc.compare_with.empty()) (void)loadPaperTable(m.robot.paper_results_file, sc.compare_with);
                    // on into the run: system, motion, pre-run checks, the first ticks (no files)
                    sc.output.render.enabled = false;
                    RunOptions o;
                    o.progress = false;
                    o.stop_after_s = kProbeSeconds;
                    o.wall_limit_s = kProbeWallSeconds;
                    (void)runScenario(sc, m, o);
                    ran_ = true;
                }
                return true;
            }
            case Input::Model: {
                const fs::path p = root_ / "models" / "input.yaml";
                writeFile(p, data, size);
                useModel(loadModelFile(p.string()));
                return true;
            }
            case Input::Urdf: {
                writeFile(root_ / "models" / "input.urdf", data, size);
                useModel(loadModelFile((root_ / "models" / "with_input_urdf.yaml").string()));
                return true;
            }
        }
    } catch (const InputError& e) {
        refusal_ = e.what();
        return false;
    }
    return false;
}

}  // namespace hydroleg::fuzz
