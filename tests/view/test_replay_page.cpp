// hydroleg view's C++ side (view/replay_page.h): base64 against RFC 4648's vectors and IEEE 754
// bit patterns, the page data of a real run decoded back against its CSVs, the HTML shell's
// escaping, the sweep index's links, and bad input named by file.
#include "hydroleg/view/replay_page.h"

#include "hydroleg/io/csv_table.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/run/simulation.h"

#include "approx.h"
#include "test_files.h"

#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace hydroleg;
namespace fs = std::filesystem;

namespace {
using hydroleg::test::kSource;

std::vector<unsigned char> unbase64(const std::string& s) {
    std::vector<unsigned char> out;
    int bits = 0;
    unsigned value = 0;  // only the low 14 bits are ever pending
    for (char c : s) {
        const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const char* p = std::strchr(alphabet, c);
        if (c == '=' || !p) break;
        value = ((value << 6) | unsigned(p - alphabet)) & 0x3fffu;
        bits += 6;
        if (bits >= 8) out.push_back(static_cast<unsigned char>((value >> (bits -= 8)) & 0xffu));
    }
    return out;
}

std::vector<double> floatsOf(const std::string& b64, bool f64) {
    const auto bytes = unbase64(b64);
    std::vector<double> out;
    for (std::size_t i = 0; i + (f64 ? 8 : 4) <= bytes.size(); i += f64 ? 8 : 4) {
        if (f64) {
            double d;
            std::memcpy(&d, &bytes[i], 8);
            out.push_back(d);
        } else {
            float f;
            std::memcpy(&f, &bytes[i], 4);
            out.push_back(f);
        }
    }
    return out;
}

/// A short standing-and-swaying run with its replay record, once per test binary.
const fs::path& shortRun() {
    static const fs::path dir = [] {
        Scenario sc = loadScenario(kSource + "/scenarios/side_to_side_switching.yaml");
        const ModelFile model = loadModelFile(sc.model_file);
        RunOptions o;
        o.progress = false;
        o.duration_override = 0.3;
        const fs::path d = test::scratchDir("view_run");
        o.out_dir = d.string();
        runScenario(sc, model, o);
        return d;
    }();
    return dir;
}

fs::path copyOfRun(const std::string& name) {
    const fs::path d = test::scratchDir(name);
    for (const char* f : {"trajectory.csv", "scene.json", "poses.csv"}) fs::copy_file(shortRun() / f, d / f);
    return d;
}

std::string inputErrorOf(const std::string& dir) {
    try {
        runPageData(dir, ViewOptions{});
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("base64: RFC 4648's test vectors, and float32 / float64 little-endian bit patterns") {
    CHECK(base64("") == "");
    CHECK(base64("f") == "Zg==");
    CHECK(base64("fo") == "Zm8=");
    CHECK(base64("foo") == "Zm9v");
    CHECK(base64("foob") == "Zm9vYg==");
    CHECK(base64("fooba") == "Zm9vYmE=");
    CHECK(base64("foobar") == "Zm9vYmFy");
    CHECK(base64Floats({1.0, -2.5}) == base64(std::string("\x00\x00\x80\x3f\x00\x00\x20\xc0", 8)));
    CHECK(base64Floats({1.0}, true) == base64(std::string("\x00\x00\x00\x00\x00\x00\xf0\x3f", 8)));
}

TEST_CASE("view data: a run's poses and plot rows decode back to its CSVs") {
    ViewOptions opts;
    opts.plot_hz = 200;
    const nlohmann::json data = runPageData(shortRun().string(), opts);
    const CsvTable poses = readCsv((shortRun() / "poses.csv").string());
    const CsvTable traj = readCsv((shortRun() / "trajectory.csv").string());
    CHECK(data["kind"] == "run");
    REQUIRE(data["poses"]["rows"] == poses.rows());
    CHECK(floatsOf(data["poses"]["time"], true) == poses.columns[0]);  // float64: exact
    const std::vector<double> packed = floatsOf(data["poses"]["data"], false);
    const auto names = data["poses"]["columns"].get<std::vector<std::string>>();
    REQUIRE(packed.size() == names.size() * poses.rows());
    const std::size_t px = std::find(names.begin(), names.end(), "pelvis_y") - names.begin();
    for (std::size_t r = 0; r < poses.rows(); ++r)
        CHECK(packed[px * poses.rows() + r] == double(float(poses.at("pelvis_y")[r])));
    // 1 kHz rows kept every 5th for 200 Hz: t = 0, 0.005, …, 0.295, and the last row (0.299)
    CHECK(data["plots"]["every"] == 5);
    const std::vector<double> t = floatsOf(data["plots"]["time"], true);
    REQUIRE(t.size() == 61);
    CHECK(t[1] == traj.columns[0][5]);
    CHECK(t.back() == traj.columns[0].back());
    const auto plot_names = data["plots"]["columns"].get<std::vector<std::string>>();
    CHECK(std::count(plot_names.begin(), plot_names.end(), "l_knee_pitch_des") == 1);
    CHECK(std::count(plot_names.begin(), plot_names.end(), "l_blend") == 1);
    CHECK(std::count(plot_names.begin(), plot_names.end(), "l_knee_pitch_tau") == 0);
    CHECK(data["summary"].is_null());  // this run wrote no summary.json: the page says so
}

TEST_CASE("view: bad input names the file") {
    const fs::path empty = test::scratchDir("view_empty");
    CHECK(inputErrorOf(empty.string()).find("no run here") != std::string::npos);
    CHECK(inputErrorOf((empty / "nowhere").string()).find("no such folder") != std::string::npos);

    const fs::path old = copyOfRun("view_old");
    fs::remove(old / "poses.csv");
    const std::string no_poses = inputErrorOf(old.string());
    CHECK(no_poses.find((old / "poses.csv").string() + ": missing") != std::string::npos);

    const fs::path cut = copyOfRun("view_cut");
    std::string csv = test::slurp(cut / "trajectory.csv");
    csv.resize(csv.size() - 300);  // mid-row, as a copy cut short would be
    std::ofstream(cut / "trajectory.csv", std::ios::trunc) << csv;
    const long lines = std::count(csv.begin(), csv.end(), '\n') + 1;
    const std::string cut_error = inputErrorOf(cut.string());
    CHECK(cut_error.find((cut / "trajectory.csv").string() + ":" + std::to_string(lines) + ":") != std::string::npos);

    const fs::path scene = copyOfRun("view_scene");
    std::ofstream(scene / "scene.json", std::ios::trunc) << "{\n \"format\": 1,\n \"bodies\": [\n";
    CHECK(inputErrorOf(scene.string()).find((scene / "scene.json").string() + ":4: not JSON") != std::string::npos);
    for (const fs::path& d : {empty, old, cut, scene}) fs::remove_all(d);
}

TEST_CASE("view: the HTML shell keeps </script> inside strings from ending the element") {
    const fs::path web = test::scratchDir("view_web");
    std::ofstream(web / "replay.js") << "var s = '</script><b>';";
    std::ofstream(web / "replay.css") << "body{}";
    const std::string html = replayHtml({{"note", "a </script> in the data"}}, "t <x>", web.string());
    std::size_t closes = 0;
    for (std::size_t at = html.find("</script>"); at != std::string::npos; at = html.find("</script>", at + 1)) ++closes;
    CHECK(closes == 2);  // the data element's and the script's own, nothing from inside them
    CHECK(html.find("a <\\/script> in the data") != std::string::npos);
    CHECK(html.find("var s = '<\\/script><b>';") != std::string::npos);
    CHECK(html.find("<title>t &lt;x&gt;</title>") != std::string::npos);
    CHECK(html.find("default-src 'none'") != std::string::npos);  // the page may fetch nothing
    fs::remove_all(web);
}

TEST_CASE("view: a sweep's index links the cells that kept their run") {
    const fs::path d = test::scratchDir("view_sweep");
    std::ofstream(d / "sweep.json") << R"({"cells": [
      {"index": 0, "scenario": "a", "set": {"motion.frequency_hz": 0.3}, "fell": false, "worst_max_abs_error_rad": 0.002},
      {"index": 1, "scenario": "a", "set": {"motion.frequency_hz": 0.5}, "fell": true, "fall_time_s": 5.1},
      {"index": 2, "scenario": "a", "set": {"motion.frequency_hz": 0.7}, "fell": false, "worst_max_abs_error_rad": 0.004}]})";
    fs::create_directories(d / "runs");
    fs::copy(shortRun(), d / "runs" / "0001");
    fs::create_directories(d / "runs" / "0002");  // a run folder without the replay's record
    std::ofstream(d / "runs" / "0002" / "trajectory.csv") << "time\n0\n";
    std::vector<std::string> replays;
    const nlohmann::json data = sweepPageData(d.string(), replays);
    CHECK(data["kind"] == "sweep");
    REQUIRE(data["cells"].size() == 3);
    CHECK(data["keys"] == nlohmann::json::array({"motion.frequency_hz"}));
    CHECK(data["cells"][0]["replay"].is_null());
    CHECK(data["cells"][1]["replay"] == "runs/0001/replay.html");
    CHECK(data["cells"][2]["replay"].is_null());
    CHECK(data["cells"][2]["replay_missing"] == "runs/0002 has no poses.csv");
    REQUIRE(replays.size() == 1);
    CHECK(fs::path(replays[0]).filename() == "0001");
    std::ofstream(d / "sweep.json", std::ios::trunc) << "{\"rows\": []}";
    CHECK_THROWS_WITH_AS(sweepPageData(d.string(), replays), doctest::Contains("no \"cells\" list"), InputError);
    fs::remove_all(d);
}
