// trajectory.h5's writer against HDF5's own reader: our shuffle and deflate of each chunk must be
// what HDF5's filter pipeline undoes, bit for bit; the columns keep their order, units and
// meanings; a writer that dies between flushes leaves a file that opens and holds whole chunks.
#include "approx.h"
#include "hydroleg/io/external_tool.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/hdf5_file.h"
#include "hydroleg/io/yaml_check.h"

#include "test_files.h"

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <vector>

namespace fs = std::filesystem;
using namespace hydroleg;

namespace {


/// Row k of a three-column table whose values cover what a run writes: smooth signals, noise,
/// zeros of both signs, NaN and infinities, subnormals and the extremes.
std::vector<double> rowOf(std::size_t k, std::mt19937_64& rng) {
    static const double specials[] = {0.0, -0.0, std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
                                      -std::numeric_limits<double>::lowest(), 1e-300};
    std::uniform_real_distribution<double> u(-1, 1);
    return {1e-3 * static_cast<double>(k), std::sin(0.01 * static_cast<double>(k)) + 1e-9 * u(rng),
            k % 7 == 0 ? specials[(k / 7) % 9] : u(rng) * std::pow(10.0, static_cast<int>(k % 40) - 20)};
}

const std::vector<ColumnInfo> kColumns = {
    {"time", "s", "simulated time"}, {"wave", "rad", "a sine"}, {"odd", "1", "special values"}};

}  // namespace

TEST_CASE("Hdf5File: a table read back by HDF5 is every value bit for bit, in order, across chunks and a part-filled flush") {
    const fs::path d = test::scratchDir("h5_roundtrip");
    const std::string path = (d / "t.h5").string();
    std::mt19937_64 rng(7);
    std::vector<std::vector<double>> rows;
    {
        Hdf5File f(path);
        f.setText("scenario_yaml", "name: x\nduration_s: 1\n");
        RowSink& t = *f.table("trajectory", kColumns, 64).release();
        std::unique_ptr<RowSink> owned(&t);
        for (std::size_t k = 0; k < 150; ++k) rows.push_back(rowOf(k, rng)), t.writeRow(rows.back());
        t.flush();  // 150 = 2 chunks and 22 rows: the third chunk written part-filled ...
        CHECK(t.rowsWritten() == 150);
        for (std::size_t k = 150; k < 300; ++k) rows.push_back(rowOf(k, rng)), t.writeRow(rows.back());
        t.close();  // ... and again once it filled
        CHECK(t.rowsWritten() == 300);
        f.close();
    }
    const CsvTable back = readHdf5Table(path, "trajectory");
    REQUIRE(back.header == std::vector<std::string>{"time", "wave", "odd"});
    REQUIRE(back.rows() == 300);
    std::size_t differ = 0;
    for (std::size_t k = 0; k < rows.size(); ++k)
        for (std::size_t c = 0; c < 3; ++c) differ += !test::sameBits(back.columns[c][k], rows[k][c]);
    CHECK(differ == 0);
    CHECK(readHdf5Text(path, "scenario_yaml") == std::optional<std::string>("name: x\nduration_s: 1\n"));
    CHECK_FALSE(readHdf5Text(path, "summary_json").has_value());
    writeHdf5Text(path, "summary_json", "{\"fell\": false}\n");  // once the run is over
    CHECK(readHdf5Text(path, "summary_json") == std::optional<std::string>("{\"fell\": false}\n"));
    CHECK(readHdf5Table(path, "trajectory").rows() == 300);  // the tables are untouched by it
    fs::remove_all(d);
}

TEST_CASE("Hdf5File: a writer killed between flushes leaves a file that opens, with the whole chunks it flushed") {
    const fs::path d = test::scratchDir("h5_killed");
    const std::string path = (d / "t.h5").string();
    std::mt19937_64 rng(3);
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < 200; ++k) rows.push_back(rowOf(k, rng));
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {  // writes 3 chunks of 64 and 8 rows more, then dies without closing anything
        Hdf5File f(path);
        std::unique_ptr<RowSink> t = f.table("trajectory", kColumns, 64);
        std::unique_ptr<RowSink> p = f.table("poses", {{"time", "s", "simulated time"}}, 16);
        for (std::size_t k = 0; k < 200; ++k) {
            t->writeRow(rows[k]);
            if (k % 10 == 0) p->writeRow({rows[k][0]});
        }
        ::_exit(0);
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    REQUIRE(WIFEXITED(status));
    const CsvTable back = readHdf5Table(path, "trajectory");
    REQUIRE(back.rows() == 192);  // the three chunks flushed; the 8 rows held in memory died with it
    std::size_t differ = 0;
    for (std::size_t k = 0; k < back.rows(); ++k)
        for (std::size_t c = 0; c < 3; ++c) differ += !test::sameBits(back.columns[c][k], rows[k][c]);
    CHECK(differ == 0);
    CHECK(readHdf5Table(path, "poses").rows() == 16);  // 20 rows taken, one chunk of 16 flushed
    // and it can be written over
    {
        Hdf5File f(path);
        std::unique_ptr<RowSink> t = f.table("trajectory", kColumns, 64);
        t->writeRow(rows[0]);
        t->close();
        f.close();
    }
    CHECK(readHdf5Table(path, "trajectory").rows() == 1);
    fs::remove_all(d);
}

TEST_CASE("Hdf5File: no tables or texts once rows are written, a bad width is refused") {
    const fs::path d = test::scratchDir("h5_order");
    Hdf5File f((d / "t.h5").string());
    std::unique_ptr<RowSink> t = f.table("trajectory", kColumns, 2);
    CHECK_THROWS_AS(t->writeRow({1.0}), std::invalid_argument);
    t->writeRow({1, 2, 3});
    t->writeRow({4, 5, 6});  // a chunk: the file is now appended to (SWMR), and makes no objects
    CHECK_THROWS_AS(f.table("poses", kColumns, 2), std::logic_error);
    CHECK_THROWS_AS(f.setText("late", "x"), std::logic_error);
    t->close();
    f.close();
    fs::remove_all(d);
}

TEST_CASE("readHdf5Table: a missing file, group or a file that is not HDF5 is InputError naming it") {
    const fs::path d = test::scratchDir("h5_bad");
    CHECK_THROWS_WITH_AS(readHdf5Table((d / "none.h5").string(), "trajectory"),
                         doctest::Contains("none.h5: no such file"), InputError);
    test::writeText(d / "text.h5", "time,x\n0,1\n");
    CHECK_THROWS_WITH_AS(readHdf5Table((d / "text.h5").string(), "trajectory"),
                         doctest::Contains("text.h5: not a readable HDF5 file"), InputError);
    {
        Hdf5File f((d / "t.h5").string());
        f.close();
    }
    CHECK_THROWS_WITH_AS(readHdf5Table((d / "t.h5").string(), "poses"), doctest::Contains("no group 'poses'"),
                         InputError);
    fs::remove_all(d);
}

TEST_CASE("readHdf5Table: columns of two lengths (a run killed during a flush) read as the rows all of them have") {
    // the file is made by h5py (Debian's python3-h5py), not by hydroleg's writer: column a one
    // chunk longer than b, as a kill between the two columns' writes of a flush leaves them
    const fs::path d = test::scratchDir("h5_uneven");
    const ToolResult py = runTool({"/usr/bin/python3", "-c",
                                   "import h5py, numpy as np, sys\n"
                                   "with h5py.File(sys.argv[1], 'w') as f:\n"
                                   "    g = f.create_group('trajectory'); g.attrs['columns'] = ['a', 'b']\n"
                                   "    g['a'] = np.arange(4096.0); g['b'] = -np.arange(2048.0)\n",
                                   (d / "uneven.h5").string()});
    REQUIRE_MESSAGE(py.exit_code == 0, py.output);
    const CsvTable t = readHdf5Table((d / "uneven.h5").string(), "trajectory");
    REQUIRE(t.header == std::vector<std::string>{"a", "b"});
    CHECK(t.rows() == 2048);
    REQUIRE(t.columns[0].size() == 2048);
    REQUIRE(t.columns[1].size() == 2048);
    std::size_t wrong = 0;
    for (std::size_t k = 0; k < 2048; ++k) wrong += t.columns[0][k] != double(k) || t.columns[1][k] != -double(k);
    CHECK(wrong == 0);
    fs::remove_all(d);
}

TEST_CASE("Hdf5File: a file it may not create is WriteError naming it") {
    CHECK_THROWS_WITH_AS(Hdf5File("/proc/hydroleg_no/t.h5"), doctest::Contains("/proc/hydroleg_no/t.h5: cannot write"),
                         WriteError);
}
