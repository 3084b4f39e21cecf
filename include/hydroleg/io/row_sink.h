// Where a run's rows go: a table of numbered columns, one row at a time, that a run hands its
// trajectory and its replay's poses to without knowing the file format (CsvWriter: trajectory.csv;
// Hdf5Table: a group of trajectory.h5) or the thread that formats them (BackgroundRows).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hydroleg {

/// A column's name, unit ("m", "rad", "1" for a pure number) and meaning, as written beside it.
struct ColumnInfo {
    std::string name, unit, meaning;
};

class RowSink {
public:
    virtual ~RowSink() = default;
    /// Takes one row of columns() values. Throws std::invalid_argument for a row of another
    /// width, WriteError when the file cannot take it (then every later call throws the same).
    virtual void writeRow(const std::vector<double>& row) = 0;
    /// Every row taken so far handed to the OS (whole rows only); throws WriteError.
    virtual void flush() = 0;
    /// flush(), then closes the file checking that too; throws WriteError. Idempotent.
    virtual void close() = 0;
    /// The rows known written whole: after a failure, the ones the file keeps.
    virtual std::size_t rowsWritten() const = 0;
    virtual std::size_t columns() const = 0;
    virtual const std::string& path() const = 0;
};

}  // namespace hydroleg
