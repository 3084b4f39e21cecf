// output.format: hdf5 end to end: a run's trajectory.h5 against the same run's trajectory.csv
// and its in-memory table, its size, and every fault the CSV's tests put the CLI through (a
// file-size limit, /dev/full, a folder it may not write, SIGINT / SIGTERM, SIGKILL and a rerun),
// and the readers that take either format (plot, view, readRunTable).
#include "approx.h"
#include "hydroleg/io/run_files.h"

#include "hydroleg/io/csv_table.h"
#include "hydroleg/io/external_tool.h"
#include "hydroleg/io/hdf5_file.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/plot/plot.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/view/replay_page.h"

#include "test_files.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using namespace hydroleg;

namespace {

using hydroleg::test::kSource;


/// `scenario` run in process into `out` in `format`, its rows also kept in `table`.
RunSummary runInto(const std::string& scenario, const std::string& format, const fs::path& out, TrajectoryTable* table,
                   std::optional<double> duration = std::nullopt) {
    const Scenario sc = loadScenario(kSource + "/scenarios/" + scenario, {{"output.format", format}});
    const ModelFile model = loadModelFile(sc.model_file);
    RunOptions o;
    o.progress = false;
    o.out_dir = out.string();
    o.table = table;
    o.duration_override = duration;
    Scenario quiet = sc;
    quiet.output.render.enabled = false;
    return runScenario(quiet, model, o);
}

/// The CSV's text of a value (its nine digits) read back as a number.
double atCsvDigits(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return std::strtod(buf, nullptr);
}

/// Every column of `h5` equal to `csv`'s at the CSV's nine digits (NaN to NaN); the count that
/// differ.
std::size_t differAtCsvDigits(const CsvTable& h5, const CsvTable& csv) {
    REQUIRE(h5.header == csv.header);
    REQUIRE(h5.rows() == csv.rows());
    std::size_t differ = 0;
    for (std::size_t c = 0; c < h5.columns.size(); ++c)
        for (std::size_t r = 0; r < h5.rows(); ++r) {
            const double a = atCsvDigits(h5.columns[c][r]), b = csv.columns[c][r];
            differ += !(a == b || (std::isnan(a) && std::isnan(b)));
        }
    return differ;
}

std::vector<std::string> argvRun(const std::string& scenario, const fs::path& out, std::vector<std::string> more = {}) {
    std::vector<std::string> a = {HYDROLEG_BINARY, "run", kSource + "/scenarios/" + scenario, "--no-render", "--quiet",
                                  "--out", out.string(), "--set", "output.format=hdf5"};
    a.insert(a.end(), more.begin(), more.end());
    return a;
}

/// The rows every column of `h5`'s table holds, as h5py (Debian's python3-h5py, not hydroleg)
/// reads the datasets' lengths; readHdf5Table returns as many. A closed file, or one whose write
/// failed (the last flush's file), has columns all of that length. A flush writes the columns one
/// after another, so a run killed during one may leave some columns a chunk longer: pass the
/// table's chunk as `killed_chunk` for a killed run's file, 0 otherwise.
std::size_t wholeRows(const fs::path& h5, const std::string& group, std::size_t killed_chunk = 0) {
    const ToolResult py = runTool({"/usr/bin/python3", "-c",
                                   "import h5py, sys; g = h5py.File(sys.argv[1], 'r', swmr=True)[sys.argv[2]]; "
                                   "print(' '.join(str(len(g[c])) for c in g))",
                                   h5.string(), group});
    REQUIRE_MESSAGE(py.exit_code == 0, py.output);
    std::istringstream in(py.output);
    std::vector<std::size_t> lengths;
    for (std::size_t n; in >> n;) lengths.push_back(n);
    REQUIRE(lengths.size() > 1);
    const std::size_t shortest = *std::min_element(lengths.begin(), lengths.end());
    for (std::size_t n : lengths) {
        CAPTURE(n);
        CHECK((n == shortest || n == shortest + killed_chunk));
    }
    CHECK(readHdf5Table(h5.string(), group).rows() == shortest);
    return shortest;
}

}  // namespace

TEST_CASE("output.format: hdf5 holds the CSV's columns and values (the CSV's digits, the run's own numbers exactly), "
          "its poses too, in at most half the CSV's bytes") {
    for (const char* scenario : {"in_air_walking.yaml", "walking_ground.yaml"}) {
        CAPTURE(scenario);
        const fs::path c = test::scratchDir("fmt_csv"), h = test::scratchDir("fmt_h5");
        TrajectoryTable table;
        const RunSummary sc = runInto(scenario, "csv", c, nullptr);
        const RunSummary sh = runInto(scenario, "hdf5", h, &table);
        REQUIRE(fs::exists(h / "trajectory.h5"));
        CHECK_FALSE(fs::exists(h / "trajectory.csv"));
        CHECK_FALSE(fs::exists(h / "poses.csv"));
        const CsvTable csv = readCsv((c / "trajectory.csv").string()), h5 = readRunTable(h.string(), "trajectory");
        CHECK(differAtCsvDigits(h5, csv) == 0);
        // full precision: the very numbers the run computed
        REQUIRE(table.header == h5.header);
        std::size_t differ = 0;
        for (std::size_t col = 0; col < h5.columns.size(); ++col)
            for (std::size_t r = 0; r < h5.rows(); ++r) differ += !test::sameBits(h5.columns[col][r], table.columns[col][r]);
        CHECK(differ == 0);
        CHECK(sh.rows == static_cast<long>(h5.rows()));
        CHECK(sh.rows == sc.rows);
        CHECK(differAtCsvDigits(readRunTable(h.string(), "poses"), readCsv((c / "poses.csv").string())) == 0);
        // the scenario as run beside the tables (the summary is the caller's: writeSummaryJson)
        CHECK(readHdf5Text((h / "trajectory.h5").string(), "scenario_yaml")->find("format: hdf5") != std::string::npos);
        // observed 0.489 (in the air) and 0.493 (the walk) of trajectory.csv + poses.csv
        const double ratio = double(fs::file_size(h / "trajectory.h5")) /
                             double(fs::file_size(c / "trajectory.csv") + fs::file_size(c / "poses.csv"));
        CAPTURE(ratio);
        CHECK(ratio <= 0.5);
        CHECK(ratio >= 0.40);  // and nothing left out
        fs::remove_all(c);
        fs::remove_all(h);
    }
}

TEST_CASE("hydroleg run --set output.format=hdf5: summary.json is stored in the file too, and the folder keeps one format") {
    const fs::path d = test::scratchDir("fmt_cli");
    fs::create_directories(d);
    test::writeText(d / "trajectory.csv", "time\n0\n");  // a previous CSV run's
    test::writeText(d / "poses.csv", "time\n0\n");
    const ToolResult r = runTool(argvRun("up_down.yaml", d, {"--duration", "2.5"}));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output.find("wrote " + (d / "trajectory.h5").string() + " (2500 rows)") != std::string::npos);
    CHECK_FALSE(fs::exists(d / "trajectory.csv"));
    CHECK_FALSE(fs::exists(d / "poses.csv"));
    const nlohmann::json j = nlohmann::json::parse(test::slurp(d / "summary.json"));
    CHECK(j.at("output_format") == "hdf5");
    CHECK(nlohmann::json::parse(*readHdf5Text((d / "trajectory.h5").string(), "summary_json")) == j);
    // and back to CSV: the .h5 goes
    const ToolResult back = runTool({HYDROLEG_BINARY, "run", kSource + "/scenarios/up_down.yaml", "--no-render", "--quiet",
                                     "--duration", "2.2", "--out", d.string()});
    REQUIRE(back.exit_code == 0);
    CHECK_FALSE(fs::exists(d / "trajectory.h5"));
    CHECK(readRunTable(d.string(), "trajectory").rows() == 2200);
    fs::remove_all(d);
}

TEST_CASE("hydroleg run, hdf5: a trajectory.h5 that cannot grow past 4 MiB (EFBIG) is exit 1 naming it, the file opens with the whole chunks written") {
    const fs::path d = test::scratchDir("h5_fsize");
    const ToolResult r = runTool(test::withFileSizeLimit(4096, argvRun("side_to_side_switching.yaml", d)));
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find((d / "trajectory.h5").string() + ": cannot write (File too large)") != std::string::npos);
    CHECK(r.output.find("HDF5-DIAG") == std::string::npos);  // HDF5's own report is not printed
    const nlohmann::json j = nlohmann::json::parse(test::slurp(d / "summary.json"));
    CHECK(j.at("output_error").get<std::string>().find("File too large") != std::string::npos);
    CHECK(j.at("duration_s").get<double>() < 10);  // the run stopped at the failure
    const std::size_t rows = wholeRows(d / "trajectory.h5", "trajectory");
    CHECK(rows >= 2048);          // observed 4096: two chunks of 2048 rows
    CHECK(rows % 2048 == 0);
    CHECK(j.at("csv_rows").get<std::size_t>() == rows);  // the count is of what the file keeps
    CHECK(fs::file_size(d / "trajectory.h5") <= 4u * 1024 * 1024);
    fs::remove_all(d);
}

TEST_CASE("hydroleg run, hdf5: a trajectory.h5 that takes no bytes (a link to /dev/full) is exit 1, and summary.json says so") {
    const fs::path d = test::scratchDir("h5_devfull");
    fs::create_symlink("/dev/full", d / "trajectory.h5");
    const ToolResult r = runTool(argvRun("up_down.yaml", d, {"--duration", "3"}));
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("trajectory.h5: cannot write (No space left on device)") != std::string::npos);
    const nlohmann::json j = nlohmann::json::parse(test::slurp(d / "summary.json"));
    CHECK(j.at("output_error").get<std::string>().find("No space left on device") != std::string::npos);
    CHECK(j.at("duration_s").get<double>() < 3);
    fs::remove_all(d);
}

TEST_CASE("hydroleg run, hdf5, into a folder it may not write is exit 2 naming it, before anything runs") {
    const fs::path d = test::scratchDir("h5_ro");
    const fs::path run = d / "run";
    fs::create_directories(run);
    fs::permissions(run, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                             fs::perms::others_read | fs::perms::others_exec);  // 0555
    fs::permissions(d, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                           fs::perms::others_exec);
    const ToolResult r = runTool(test::unprivileged(argvRun("up_down.yaml", run)));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(run.string() + ": output directory is not writable") != std::string::npos);
    CHECK(fs::is_empty(run));
    fs::permissions(run, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(d);
}

TEST_CASE("hydroleg run, hdf5: SIGINT / SIGTERM close the file (it opens without SWMR), its rows whole, exit 130 / 143") {
    for (const auto& [sig, code] : std::vector<std::pair<int, int>>{{SIGINT, 130}, {SIGTERM, 143}}) {
        CAPTURE(sig);
        const fs::path d = test::scratchDir("h5_signal" + std::to_string(sig));
        const std::string cmd = std::string(HYDROLEG_BINARY) + " run " + kSource +
                                "/scenarios/in_air_walking.yaml --quiet --no-render --set output.format=hdf5 --out " +
                                d.string() + " > /dev/null 2>&1 & pid=$!; while [ ! -s " + d.string() +
                                "/trajectory.h5 ]; do sleep 0.02; done; sleep 0.1; kill -" + std::to_string(sig) +
                                " $pid; wait $pid; exit $?";
        const int status = std::system(("bash -c '" + cmd + "'").c_str());
        REQUIRE(WIFEXITED(status));
        CHECK(WEXITSTATUS(status) == code);
        const nlohmann::json j = nlohmann::json::parse(test::slurp(d / "summary.json"));
        CHECK(j.at("interrupted").get<bool>());
        CHECK(j.at("duration_s").get<double>() < 8.0);
        CHECK(wholeRows(d / "trajectory.h5", "trajectory") == j.at("csv_rows").get<std::size_t>());
        // closed: h5py's plain open works, and the summary is in it
        const ToolResult py = runTool({"/usr/bin/python3", "-c",  // Debian's, with python3-h5py
                                       "import h5py, json, sys; f = h5py.File(sys.argv[1], 'r'); "
                                       "print(len(f['trajectory/time']), json.loads(f.attrs['summary_json'])['csv_rows'])",
                                       (d / "trajectory.h5").string()});
        INFO(py.output);
        CHECK(py.exit_code == 0);
        const std::string n = std::to_string(j.at("csv_rows").get<std::size_t>());
        CHECK(py.output.find(n + " " + n) != std::string::npos);
        fs::remove_all(d);
    }
}

TEST_CASE("hydroleg run, hdf5: SIGKILL leaves a file that opens with the chunks flushed, and a rerun writes it anew") {
    const fs::path d = test::scratchDir("h5_kill");
    // 600 s of side to side (far longer than the test): killed once a chunk or more is on disk
    const std::string run = std::string(HYDROLEG_BINARY) + " run " + kSource +
                            "/scenarios/side_to_side_switching.yaml --duration 600 --quiet --no-render "
                            "--set output.format=hdf5 --out " + d.string();
    const std::string cmd = run + " > /dev/null 2>&1 & pid=$!; while [ $(stat -c %s " + (d / "trajectory.h5").string() +
                            " 2>/dev/null || echo 0) -lt 3000000 ]; do sleep 0.02; done; kill -KILL $pid; wait $pid; exit $?";
    const int status = std::system(("bash -c '" + cmd + "'").c_str());
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 128 + SIGKILL);  // it was still running: killed mid-write
    CHECK_FALSE(fs::exists(d / "summary.json"));
    // killed at any instruction: during a flush, some columns may hold one chunk more
    const std::size_t rows = wholeRows(d / "trajectory.h5", "trajectory", 2048);
    CHECK(rows > 0);
    CHECK(rows % 2048 == 0);  // whole chunks
    CHECK(rows < 600000);
    CHECK(wholeRows(d / "trajectory.h5", "poses", 256) % 256 == 0);
    // the folder's lock (a flock) went with the process: a rerun takes it, and writes anew
    const ToolResult again = runTool(argvRun("side_to_side_switching.yaml", d, {"--duration", "2"}));
    INFO(again.output);
    CHECK(again.exit_code == 0);
    CHECK(wholeRows(d / "trajectory.h5", "trajectory") == 2000);
    fs::remove_all(d);
}

TEST_CASE("hydroleg plot and view read an HDF5 run as they read a CSV one") {
    const fs::path h = test::scratchDir("h5_readers"), c = test::scratchDir("csv_readers");
    runInto("side_to_side_switching.yaml", "hdf5", h, nullptr, 0.6);
    runInto("side_to_side_switching.yaml", "csv", c, nullptr, 0.6);
    const std::vector<std::string> pngs = plotRun(h.string());
    CHECK(pngs.size() == plotRun(c.string()).size());
    for (const std::string& p : pngs) CHECK(fs::file_size(p) > 10000);
    // the data gnuplot drew: the run's trajectory at the CSV's digits, in plots/
    CHECK(differAtCsvDigits(readCsv((h / "plots" / "trajectory.csv").string()), readCsv((c / "trajectory.csv").string())) == 0);
    ViewOptions opts;
    const nlohmann::json a = runPageData(h.string(), opts), b = runPageData(c.string(), opts);
    CHECK(a["poses"]["rows"] == b["poses"]["rows"]);
    CHECK(a["plots"]["rows"] == b["plots"]["rows"]);
    CHECK(a["plots"]["columns"] == b["plots"]["columns"]);
    CHECK(a["poses"]["columns"] == b["poses"]["columns"]);
    fs::remove_all(h);
    fs::remove_all(c);
}

TEST_CASE("sweep --set output.format=hdf5 --keep-runs: each cell's run is a trajectory.h5, and the sweep's index links their replays") {
    const fs::path d = test::scratchDir("h5_sweep");
    const ToolResult r = runTool({HYDROLEG_BINARY, "sweep", kSource + "/scenarios/up_down.yaml", "--set", "output.format=hdf5",
                                  "--set", "motion.frequency_hz=0.3,0.5", "--duration", "2", "--keep-runs", "--out",
                                  d.string()});
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    for (const char* cell : {"0000", "0001"}) {
        CAPTURE(cell);
        CHECK(readRunTable((d / "runs" / cell).string(), "trajectory").rows() == 2000);
        CHECK_FALSE(fs::exists(d / "runs" / cell / "trajectory.csv"));
    }
    // the sweep's index (the page's data: the page itself needs `make web`'s bundle) links both
    std::vector<std::string> replays;
    const nlohmann::json index = sweepPageData(d.string(), replays);
    CHECK(replays.size() == 2);
    REQUIRE(index["cells"].size() == 2);
    CHECK(index["cells"][1]["replay"] == "runs/0001/replay.html");
    CHECK(runPageData((d / "runs" / "0001").string(), ViewOptions{})["poses"]["rows"] == 200);  // 2 s at 100 Hz
    fs::remove_all(d);
}
