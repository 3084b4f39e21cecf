#include "hydroleg/io/csv_writer.h"
#include "hydroleg/io/number_format.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hydroleg {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header)
    : columns_(header.size()) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
    std::string line;
    for (std::size_t i = 0; i < header.size(); ++i) line += (i ? "," : "") + header[i];
    line += "\n";
    std::fputs(line.c_str(), file_);
}

CsvWriter::~CsvWriter() {
    if (file_) std::fclose(file_);
}

// Nine significant digits ("%.9g", locale-free, byte-identical to std::to_chars(general, 9) in a
// third of its time: number_format.h); NaN and infinities read as nan/inf.
std::string CsvWriter::format(double v) {
    char buf[32];
    return std::string(buf, formatSignificant9(buf, v));
}

void CsvWriter::writeRow(const std::vector<double>& row) {
    if (row.size() != columns_)
        throw std::invalid_argument("CSV row has " + std::to_string(row.size()) +
                                    " values, header has " + std::to_string(columns_));
    line_.resize(33 * row.size() + 1);  // ≤ 32 characters a number, its comma, the newline
    char* p = line_.data();
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (i) *p++ = ',';
        p = formatSignificant9(p, row[i]);
    }
    *p++ = '\n';
    std::fwrite(line_.data(), 1, static_cast<std::size_t>(p - line_.data()), file_);
}

void CsvWriter::flush() { std::fflush(file_); }

}  // namespace hydroleg
