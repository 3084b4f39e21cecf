// A small streaming CSV writer: header once, then rows of numbers in a fixed format
// (9 significant digits, "%.9g": number_format.h), so the same run always gives byte-identical files and rows already written survive
// a run that stops early.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace hydroleg {

class CsvWriter {
public:
    /// Opens (truncates) `path`; throws std::runtime_error if it cannot be written.
    CsvWriter(const std::string& path, const std::vector<std::string>& header);
    ~CsvWriter();
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    /// Throws std::invalid_argument if the row's width differs from the header's.
    void writeRow(const std::vector<double>& row);
    void flush();
    std::size_t columns() const { return columns_; }

    /// The text of one value as written to the file.
    static std::string format(double v);

private:
    std::FILE* file_ = nullptr;
    std::size_t columns_ = 0;
    std::string line_;
};

}  // namespace hydroleg
