#include "hydroleg/io/csv_writer.h"

#include <charconv>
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

namespace {
// Shortest-exact is not needed, nine significant digits are: std::to_chars gives them
// locale-free and several times faster than snprintf. NaN and infinities read as nan/inf.
char* formatInto(char* first, char* last, double v) {
    return std::to_chars(first, last, v, std::chars_format::general, 9).ptr;
}
}  // namespace

std::string CsvWriter::format(double v) {
    char buf[32];
    return std::string(buf, formatInto(buf, buf + sizeof buf, v));
}

void CsvWriter::writeRow(const std::vector<double>& row) {
    if (row.size() != columns_)
        throw std::invalid_argument("CSV row has " + std::to_string(row.size()) +
                                    " values, header has " + std::to_string(columns_));
    line_.clear();
    char buf[32];
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (i) line_ += ',';
        line_.append(buf, formatInto(buf, buf + sizeof buf, row[i]));
    }
    line_ += '\n';
    std::fputs(line_.c_str(), file_);
}

void CsvWriter::flush() { std::fflush(file_); }

}  // namespace hydroleg
