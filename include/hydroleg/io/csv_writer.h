// A small streaming CSV writer: header once, then rows of numbers in a fixed format
// (9 significant digits, "%.9g": number_format.h), so the same run always gives byte-identical
// files. Every write is checked: a failure (no space, an I/O error) throws WriteError naming the
// file and the OS's reason, and the file is cut back to its last complete row, so what was
// written stays readable and nothing half-written passes for a row.
#pragma once

#include "hydroleg/io/row_sink.h"

#include <cstddef>
#include <string>
#include <vector>

namespace hydroleg {

class CsvWriter final : public RowSink {
public:
    /// Opens (truncates) `path` and writes the header; throws WriteError if it cannot.
    CsvWriter(const std::string& path, const std::vector<std::string>& header);
    /// Closes without throwing (call close() to learn of a failure).
    ~CsvWriter() override;
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    /// Throws std::invalid_argument if the row's width differs from the header's, WriteError
    /// when the file cannot take it (then every later call throws the same).
    void writeRow(const std::vector<double>& row) override;
    /// Hands the buffered rows to the OS; throws WriteError.
    void flush() override;
    /// flush(), then closes the file checking that too; throws WriteError. Idempotent.
    void close() override;
    /// The rows the file holds whole (after a failed write, those before the row it cut).
    std::size_t rowsWritten() const override { return rows_committed_; }
    std::size_t columns() const override { return columns_; }
    const std::string& path() const override { return path_; }

    /// The text of one value as written to the file.
    static std::string format(double v);

private:
    void append(const char* data, std::size_t size);
    [[noreturn]] void fail(int os_error);

    std::string path_;
    int fd_ = -1;
    std::size_t columns_ = 0;
    std::string buffer_;          ///< whole rows not yet written
    std::size_t committed_ = 0;   ///< bytes of the file known written, ending on a row
    std::size_t rows_buffered_ = 0, rows_committed_ = 0;
    std::string line_;
    std::string error_;           ///< the first failure, repeated by later calls
};

}  // namespace hydroleg
