// Every input the fuzzers ever crashed on (fuzz/regressions/<scenario|model|urdf>/), and every
// shipped file as its own seed, fed to the loaders again: each is accepted or refused with an
// InputError, never anything else (fuzz/loader_probe.h).
#include "loader_probe.h"

#include "test_files.h"

#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using hydroleg::fuzz::Input;

namespace {
using hydroleg::test::kRoot;

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& ext = "") {
    std::vector<fs::path> out;
    if (!fs::is_directory(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && (ext.empty() || e.path().extension() == ext) && e.path().filename() != "README.md" &&
            e.path().filename() != "expected.yaml")
            out.push_back(e.path());
    return out;
}

bool probeFile(hydroleg::fuzz::Sandbox& box, Input which, const fs::path& p) {
    const std::string bytes = hydroleg::test::slurp(p);
    return box.probe(which, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}
}  // namespace

TEST_CASE("fuzz regressions: every saved input has its expected outcome (fuzz/regressions/expected.yaml)") {
    hydroleg::fuzz::Sandbox box(kRoot);
    const YAML::Node expected = YAML::LoadFile((kRoot / "fuzz" / "regressions" / "expected.yaml").string());
    int n = 0;
    for (Input which : {Input::Scenario, Input::Model, Input::Urdf})
        for (const fs::path& p : filesIn(kRoot / "fuzz" / "regressions" / inputName(which))) {
            const std::string key = std::string(inputName(which)) + "/" + p.filename().string();
            CAPTURE(key);
            const YAML::Node e = expected[key];
            REQUIRE_MESSAGE(e.IsMap(), "no expected outcome in fuzz/regressions/expected.yaml");
            bool accepted = false;
            REQUIRE_NOTHROW(accepted = probeFile(box, which, p));
            const std::string outcome = e["outcome"].as<std::string>();
            if (outcome == "runs") {
                CHECK(accepted);
                if (which == Input::Scenario) CHECK(box.ran());
            } else {
                REQUIRE(outcome == "refused");
                CHECK_FALSE(accepted);
                CAPTURE(box.refusal());
                CHECK(box.refusal().find(e["names"].as<std::string>()) != std::string::npos);
            }
            ++n;
        }
    CHECK(n == int(expected.size()));  // and no line without its file
    MESSAGE(n << " saved inputs");
}

TEST_CASE("fuzz probe: the seeds (every shipped file) load, and a broken one is refused") {
    hydroleg::fuzz::Sandbox box(kRoot);
    for (const fs::path& p : filesIn(kRoot / "scenarios", ".yaml")) {
        CAPTURE(p.string());
        CHECK(probeFile(box, Input::Scenario, p));
        CHECK(box.ran());  // on into the simulation: system, motion, checks, the first ticks
    }
    CHECK(probeFile(box, Input::Model, kRoot / "models" / "hydroleg_humanoid.yaml"));
    CHECK(probeFile(box, Input::Urdf, kRoot / "models" / "hydroleg_humanoid.urdf"));
    const std::string broken = "name: x\nmodel: [";
    CHECK_FALSE(box.probe(Input::Scenario, reinterpret_cast<const std::uint8_t*>(broken.data()), broken.size()));
    CHECK_FALSE(box.probe(Input::Urdf, reinterpret_cast<const std::uint8_t*>(broken.data()), broken.size()));
}
