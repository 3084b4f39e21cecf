#include "hydroleg/io/run_files.h"

#include "hydroleg/io/background_rows.h"
#include "hydroleg/io/csv_writer.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/hdf5_file.h"
#include "hydroleg/io/yaml_check.h"

#include <sched.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace hydroleg {

namespace {
// Rows a block handed to the writer thread (background_rows.h): 128 rows are 128 ms of a 1 kHz
// trajectory, so a failed write stops the run within about that much simulated time.
constexpr std::size_t kBlockRows = 128;
}  // namespace

const char* trajectoryFileName(OutputFormat format) {
    return format == OutputFormat::Hdf5 ? "trajectory.h5" : "trajectory.csv";
}

int usableCores() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
    return CPU_COUNT(&set);
}

RunFiles::RunFiles(const std::string& dir, OutputFormat format,
                   const std::vector<std::pair<std::string, std::string>>& texts, bool background)
    : dir_(dir), format_(format), background_(background) {
    std::error_code ec;  // the other format's tables, from a run before, never pass for this one's
    if (format == OutputFormat::Hdf5) {
        for (const char* old : {"trajectory.csv", "poses.csv"}) fs::remove(fs::path(dir) / old, ec);
        h5_ = std::make_unique<Hdf5File>(pathOf("trajectory"));
        for (const auto& [name, text] : texts) h5_->setText(name, text);
    } else {
        fs::remove(fs::path(dir) / "trajectory.h5", ec);
    }
}

RunFiles::~RunFiles() {
    try {
        close();
    } catch (const std::exception&) {
    }
}

std::string RunFiles::pathOf(const std::string& name) const {
    return (fs::path(dir_) / (format_ == OutputFormat::Hdf5 ? std::string("trajectory.h5") : name + ".csv")).string();
}

RowSink& RunFiles::table(const std::string& name, const std::vector<ColumnInfo>& columns, std::size_t chunk_rows) {
    std::unique_ptr<RowSink> sink;
    if (format_ == OutputFormat::Hdf5) {
        sink = h5_->table(name, columns, chunk_rows);
    } else {
        std::vector<std::string> header;
        for (const ColumnInfo& c : columns) header.push_back(c.name);
        sink = std::make_unique<CsvWriter>(pathOf(name), header);
    }
    if (background_)
        tables_.push_back(std::make_unique<BackgroundRows>(std::move(sink), kBlockRows));
    else
        tables_.push_back(std::move(sink));
    return *tables_.back();
}

void RunFiles::close() {
    if (closed_) return;
    closed_ = true;
    std::string first;
    std::string first_path;
    for (auto& t : tables_) {
        try {
            t->close();
        } catch (const WriteError& e) {
            if (first.empty()) first = e.why(), first_path = e.path();
        }
    }
    if (h5_) {
        try {
            h5_->close();
        } catch (const WriteError& e) {
            if (first.empty()) first = e.why(), first_path = e.path();
        }
    }
    if (!first.empty()) throw WriteError(first_path, first);
}

bool hasRunTable(const std::string& dir, const std::string& name) {
    return fs::exists(fs::path(dir) / (name + ".csv")) || fs::exists(fs::path(dir) / "trajectory.h5");
}

CsvTable readRunTable(const std::string& dir, const std::string& name) {
    const fs::path csv = fs::path(dir) / (name + ".csv"), h5 = fs::path(dir) / "trajectory.h5";
    if (fs::exists(csv)) return readCsv(csv.string());
    if (fs::exists(h5)) return readHdf5Table(h5.string(), name);
    throw InputError(csv.string(), "missing (nor is there a trajectory.h5)");
}

}  // namespace hydroleg
