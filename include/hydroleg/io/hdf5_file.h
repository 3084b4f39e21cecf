// A run's trajectory.h5 (output.format: hdf5; docs/outputs.md's layout): HDF5 that h5py, MATLAB
// and Julia read without hydroleg.
//   - Each table (the trajectory, the replay's poses) is a group; each of its columns a float64
//     dataset of the column's name, chunked and compressed (shuffle + deflate), that grows a chunk
//     at a time, with its unit and meaning as attributes. The group's `columns` attribute keeps
//     their order, and the group tracks creation order, so h5py lists them as the CSV's header.
//   - Texts (the scenario's YAML, summary.json) are string attributes of the root.
//   - The file is written in HDF5's single-writer/multiple-reader mode (SWMR) and flushed at
//     every chunk, so a run killed mid-write (SIGKILL, power) leaves a file that opens with
//     H5F_ACC_SWMR_READ (h5py: `h5py.File(p, "r", swmr=True)`), whose columns hold whole chunks.
//     readHdf5Table opens either, and reads the rows every column has.
// HDF5 as Debian builds it is not thread-safe: every call here holds one process-wide lock.
#pragma once

#include "hydroleg/io/csv_table.h"
#include "hydroleg/io/row_sink.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hydroleg {

class Hdf5File {
public:
    /// Creates (truncates) `path`; throws WriteError.
    explicit Hdf5File(const std::string& path);
    /// Closes without throwing (call close() to learn of a failure).
    ~Hdf5File();
    Hdf5File(const Hdf5File&) = delete;
    Hdf5File& operator=(const Hdf5File&) = delete;

    /// A string attribute of the root; before the first row. Throws WriteError.
    void setText(const std::string& name, const std::string& text);
    /// The group `group` with a dataset per column, `chunk_rows` rows a chunk; before the first
    /// row of any table (SWMR creates no objects). Its rows go to the file a chunk at a time, and
    /// at flush(). Throws WriteError.
    std::unique_ptr<RowSink> table(const std::string& group, const std::vector<ColumnInfo>& columns,
                                   std::size_t chunk_rows);
    /// Closes the file (its tables closed first); throws WriteError. Idempotent.
    void close();
    const std::string& path() const;

    struct Shared;

private:
    std::shared_ptr<Shared> file_;
};

/// The table `group` of an HDF5 file written by Hdf5File: its `columns` in order, each cut to the
/// rows every column has (a killed run's columns may differ by a chunk). InputError naming the
/// file for a missing file, group or column, or a file HDF5 cannot open.
CsvTable readHdf5Table(const std::string& path, const std::string& group);
/// A string attribute of the root, if the file has it; InputError as readHdf5Table.
std::optional<std::string> readHdf5Text(const std::string& path, const std::string& name);
/// Sets a string attribute of the root of a closed file (summary.json, once the run is over);
/// throws WriteError.
void writeHdf5Text(const std::string& path, const std::string& name, const std::string& text);

}  // namespace hydroleg
