// Failed writes are seen, named and never pass for a result: the CSV writer and the whole-file
// writer against /dev/full (an injected "no space" on every write), a file-size limit
// (RLIMIT_FSIZE: the write that passes it fails with EFBIG, as a full disk fails mid-file) and a
// folder this process may not write (its mode 0555; as root, the run is dropped to nobody with
// setpriv, as root passes any mode), and the CLI's exit codes and summary.json for each. None
// needs root or a mount, and none skips.
#include "hydroleg/io/csv_writer.h"
#include "hydroleg/io/external_tool.h"
#include "hydroleg/io/file_write.h"

#include "test_files.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <unistd.h>

#include <fcntl.h>
#include <sys/stat.h>

#include <csignal>
#include <filesystem>
#include <thread>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace hydroleg;

namespace {

using hydroleg::test::kSource;

/// This process's file-size limit set to `bytes` while it lives, SIGXFSZ ignored (so a write past
/// the limit fails with EFBIG instead of ending the process); both restored after.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes) {
        REQUIRE(::getrlimit(RLIMIT_FSIZE, &old_) == 0);
        old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit lim = old_;
        lim.rlim_cur = bytes;
        REQUIRE(::setrlimit(RLIMIT_FSIZE, &lim) == 0);
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &old_);
        std::signal(SIGXFSZ, old_handler_);
    }

private:
    rlimit old_{};
    void (*old_handler_)(int) = SIG_DFL;
};

/// Every line of a CSV has the header's number of fields and the file ends on a newline.
void checkWholeRows(const fs::path& csv, std::size_t* rows) {
    const std::string text = test::slurp(csv);
    REQUIRE(!text.empty());
    CHECK(text.back() == '\n');
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
    const long width = fields(line);
    *rows = 0;
    while (std::getline(in, line)) {
        INFO("row " << *rows + 1);
        CHECK(fields(line) == width);
        ++*rows;
    }
}

}  // namespace

TEST_CASE("writeFileAtomic: the whole text, and a failure leaves the old file and no temporary") {
    const fs::path d = test::scratchDir("file_write");
    const fs::path f = d / "out.json";
    writeFileAtomic(f.string(), "first\n");
    CHECK(test::slurp(f) == "first\n");
    writeFileAtomic(f.string(), "second\n");
    CHECK(test::slurp(f) == "second\n");
    try {
        writeFileAtomic((d / "no" / "such" / "x").string(), "x");
        FAIL("no throw");
    } catch (const WriteError& e) {
        CHECK(std::string(e.what()).find((d / "no" / "such" / "x").string()) != std::string::npos);
        CHECK(e.why() == "No such file or directory");
    }
    std::size_t left = 0;
    for (const auto& e : fs::directory_iterator(d)) left += e.path().filename() != "out.json";
    CHECK(left == 0);
    fs::remove_all(d);
}

TEST_CASE("CsvWriter: no space on every write (/dev/full) throws WriteError naming the file, again on each call") {
    CsvWriter w("/dev/full", {"a", "b"});
    std::vector<double> row{1.25, -2.5};
    bool thrown = false;
    try {  // the buffer goes out at 64 KiB: a few thousand rows reach the device
        for (int i = 0; i < 100000 && !thrown; ++i) w.writeRow(row);
        w.close();
    } catch (const WriteError& e) {
        thrown = true;
        CHECK(std::string(e.what()) == "/dev/full: cannot write (No space left on device)");
    }
    CHECK(thrown);
    CHECK_THROWS_AS(w.writeRow(row), WriteError);
    CHECK_THROWS_AS(w.close(), WriteError);
    CHECK_THROWS_AS(CsvWriter("/proc/hydroleg/t.csv", {"a"}), WriteError);
}

TEST_CASE("CsvWriter past a 64 KiB file-size limit (EFBIG) keeps only whole rows") {
    const fs::path d = test::scratchDir("csv_fsize");
    const fs::path csv = d / "t.csv";
    std::size_t written = 0;
    {
        FileSizeLimit limit(64 * 1024);
        try {
            CsvWriter w(csv.string(), {"t", "x", "y", "z"});
            for (int i = 0; i < 100000; ++i, ++written) w.writeRow({i * 1e-3, 1.0 / (i + 3), -0.125 * i, 3.0e-7 * i});
            w.close();
            FAIL("a 64 KiB file took 100000 rows");
        } catch (const WriteError& e) {
            CHECK(std::string(e.what()) == csv.string() + ": cannot write (File too large)");
        }
    }
    std::size_t rows = 0;
    checkWholeRows(csv, &rows);
    CHECK(rows > 100);       // what fitted stayed
    CHECK(rows <= written);  // and no row the writer never finished
    CHECK(fs::file_size(csv) <= 64 * 1024);
    fs::remove_all(d);
}

TEST_CASE("hydroleg run: a trajectory.csv that cannot grow past 1 MiB (EFBIG) is exit 1 naming it, its rows stay whole, summary.json says so") {
    const fs::path out = test::scratchDir("run_fsize");
    const ToolResult r = runTool(test::withFileSizeLimit(1024, {HYDROLEG_BINARY, "run", kSource + "/scenarios/side_to_side_switching.yaml",
                                                         "--no-render", "--quiet", "--out", out.string()}));
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find((out / "trajectory.csv").string() + ": cannot write (File too large)") != std::string::npos);
    CHECK(r.output.find("wrote " + (out / "trajectory.csv").string()) == std::string::npos);  // never reported as written
    std::size_t rows = 0;
    checkWholeRows(out / "trajectory.csv", &rows);
    CHECK(rows > 100);
    CHECK(fs::file_size(out / "trajectory.csv") <= 1024 * 1024);
    // summary.json is small enough to be written, and says what failed and when
    const nlohmann::json j = nlohmann::json::parse(test::slurp(out / "summary.json"));
    REQUIRE(j.at("output_error").is_string());
    CHECK(j.at("output_error").get<std::string>().find("File too large") != std::string::npos);
    CHECK(j.at("duration_s").get<double>() < 15);  // the run stopped at the failure
    for (const auto& e : fs::directory_iterator(out))
        CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
    fs::remove_all(out);
}

TEST_CASE("hydroleg run: a trajectory.csv that takes no bytes (a link to /dev/full) is exit 1, and summary.json says so") {
    const fs::path out = test::scratchDir("run_devfull");
    fs::create_symlink("/dev/full", out / "trajectory.csv");
    const ToolResult r = runTool({HYDROLEG_BINARY, "run", kSource + "/scenarios/up_down.yaml", "--no-render",
                                  "--quiet", "--duration", "3", "--out", out.string()});
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("trajectory.csv: cannot write (No space left on device)") != std::string::npos);
    const nlohmann::json j = nlohmann::json::parse(test::slurp(out / "summary.json"));
    REQUIRE(j.at("output_error").is_string());
    CHECK(j.at("output_error").get<std::string>().find("No space left on device") != std::string::npos);
    CHECK(j.at("duration_s").get<double>() < 3);  // the run stopped at the failure
    fs::remove_all(out);
}

TEST_CASE("hydroleg run into a folder it may not write is exit 2 naming it, before anything runs") {
    const fs::path d = test::scratchDir("run_ro");
    const fs::path run = d / "run";
    fs::create_directories(run);
    fs::permissions(d, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                           fs::perms::others_exec);
    fs::permissions(run, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                             fs::perms::others_read | fs::perms::others_exec);  // 0555
    const ToolResult r = runTool(test::unprivileged({HYDROLEG_BINARY, "run", kSource + "/scenarios/up_down.yaml", "--no-render",
                                               "--quiet", "--out", run.string()}));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(run.string() + ": output directory is not writable") != std::string::npos);
    CHECK(fs::is_empty(run));
    fs::permissions(run, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(d);
}

TEST_CASE("a failed whole-file write over a model file (as tune/zmp-identify --write) leaves it as it was, and no temporary") {
    const fs::path d = test::scratchDir("model_write");
    const fs::path model = d / "model.yaml";
    fs::copy_file(kSource + "/models/hydroleg_humanoid.yaml", model);
    const std::string before = test::slurp(model);
    {
        FileSizeLimit limit(1024);  // the new text is 100 KiB: its temporary fails part-way
        try {
            writeFileAtomic(model.string(), std::string(100 * 1024, 'x'));
            FAIL("a 100 KiB write under a 1 KiB limit succeeded");
        } catch (const WriteError& e) {
            CHECK(std::string(e.what()).find(model.string()) != std::string::npos);
            CHECK(e.why() == "File too large");
        }
    }
    CHECK(test::slurp(model) == before);
    std::size_t left = 0;
    for (const auto& e : fs::directory_iterator(d)) left += e.path().filename() != "model.yaml";
    CHECK(left == 0);
    fs::remove_all(d);
}

TEST_CASE("hydroleg run: an I/O error on trajectory.csv (a pipe whose reader leaves: EPIPE) is exit 1 naming the file") {
    const fs::path out = test::scratchDir("run_epipe");
    const fs::path fifo = out / "trajectory.csv";
    REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
    std::thread reader([&] {  // reads the first 4 KiB, then goes away
        const int fd = ::open(fifo.c_str(), O_RDONLY);
        if (fd < 0) return;
        char buf[4096];
        ssize_t got = 0;
        while (got < 4096) {
            const ssize_t n = ::read(fd, buf, sizeof buf - got);
            if (n <= 0) break;
            got += n;
        }
        ::close(fd);
    });
    const ToolResult r = runTool({HYDROLEG_BINARY, "run", kSource + "/scenarios/up_down.yaml", "--no-render",
                                  "--quiet", "--duration", "3", "--out", out.string()});
    // should the run have failed before it opened the pipe, free the reader waiting for a writer
    const int unblock = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (unblock >= 0) ::close(unblock);
    reader.join();
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("trajectory.csv: cannot write (Broken pipe)") != std::string::npos);
    const nlohmann::json j = nlohmann::json::parse(test::slurp(out / "summary.json"));
    CHECK(j.at("output_error").get<std::string>().find("Broken pipe") != std::string::npos);
    fs::remove_all(out);
}
