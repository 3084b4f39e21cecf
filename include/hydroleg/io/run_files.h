// A run's tables in its folder, in the scenario's output.format:
//   - csv: trajectory.csv and poses.csv, "%.9g" text (csv_writer.h);
//   - hdf5: one trajectory.h5 with the groups `trajectory` and `poses` and the scenario as text
//     (hdf5_file.h).
// Each table is written on a thread of its own (background_rows.h) where the process has a core to
// spare: on one core (or with every core running a sweep's runs) the thread only adds its
// switches, 4-9 % of a trial's wall time (docs/performance.md). A folder keeps one format:
// opening a run's files removes the other format's tables a previous run left there.
#pragma once

#include "hydroleg/io/csv_table.h"
#include "hydroleg/io/row_sink.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hydroleg {

enum class OutputFormat { Csv, Hdf5 };

class Hdf5File;

class RunFiles {
public:
    /// Opens the run's files in `dir` (trajectory.h5 at once, with `texts` as its root's string
    /// attributes; a CSV at its table()); throws WriteError.
    /// `background`: each table written on its own thread (background_rows.h); else as the run
    /// goes, on its thread.
    RunFiles(const std::string& dir, OutputFormat format, const std::vector<std::pair<std::string, std::string>>& texts,
             bool background = true);
    /// Closes without throwing (call close() to learn of a failure).
    ~RunFiles();
    RunFiles(const RunFiles&) = delete;
    RunFiles& operator=(const RunFiles&) = delete;

    /// The table `name` ("trajectory", "poses"), owned here; all of them before the first row.
    /// `chunk_rows`: HDF5's chunk (and flush) length. Throws WriteError.
    RowSink& table(const std::string& name, const std::vector<ColumnInfo>& columns, std::size_t chunk_rows);
    /// Closes every table, then the file; throws the first WriteError. Idempotent.
    void close();
    OutputFormat format() const { return format_; }
    /// Where the table `name` is written: DIR/name.csv, or DIR/trajectory.h5.
    std::string pathOf(const std::string& name) const;

private:
    std::string dir_;
    OutputFormat format_;
    bool background_;
    std::unique_ptr<Hdf5File> h5_;
    std::vector<std::unique_ptr<RowSink>> tables_;
    bool closed_ = false;
};

/// The cores this process may run on (its CPU affinity: a Slurm task's, taskset's).
int usableCores();

/// The file name a run writes its trajectory to: "trajectory.csv" or "trajectory.h5".
const char* trajectoryFileName(OutputFormat format);
/// Whether `dir` holds a run's table `name` (name.csv, or a trajectory.h5, whose groups are read
/// when it is opened).
bool hasRunTable(const std::string& dir, const std::string& name);
/// The table `name` of the run in `dir`: DIR/name.csv if there is one, else the group `name` of
/// DIR/trajectory.h5; InputError naming what is missing or malformed.
CsvTable readRunTable(const std::string& dir, const std::string& name);

}  // namespace hydroleg
