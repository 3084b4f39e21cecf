// Reading a run's CSV back (hydroleg plot works from trajectory.csv alone): the header and
// every column as numbers; "nan" cells (no ZMP without ground load) read as NaN.
#pragma once

#include <string>
#include <vector>

namespace hydroleg {

struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<double>> columns;  ///< columns[c][row]

    size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
    /// Index of a named column, or -1.
    int column(const std::string& name) const;
    /// The named column; throws InputError naming the file's missing column.
    const std::vector<double>& at(const std::string& name) const;
    std::string file;
};

/// Reads a header line and rows of numbers; InputError (file:line) on a malformed file.
CsvTable readCsv(const std::string& path);

}  // namespace hydroleg
