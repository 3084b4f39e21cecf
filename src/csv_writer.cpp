#include "hydroleg/csv_writer.h"

#include "hydroleg/robot_model.h"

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

std::string CsvWriter::format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

void CsvWriter::writeRow(const std::vector<double>& row) {
    if (row.size() != columns_)
        throw std::invalid_argument("CSV row has " + std::to_string(row.size()) +
                                    " values, header has " + std::to_string(columns_));
    line_.clear();
    char buf[32];
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (i) line_ += ',';
        std::snprintf(buf, sizeof buf, "%.9g", row[i]);
        line_ += buf;
    }
    line_ += '\n';
    std::fputs(line_.c_str(), file_);
}

void CsvWriter::flush() { std::fflush(file_); }

std::vector<std::string> trajectoryHeader() {
    std::vector<std::string> h = {"time"};
    for (const auto& j : jointNames())
        for (const char* suffix : {"_des", "_pos", "_vel", "_tau", "_u"}) h.push_back(j + suffix);
    for (const char* c : {"l_blend", "r_blend", "pelvis_x", "pelvis_y", "pelvis_z"}) h.push_back(c);
    return h;
}

}  // namespace hydroleg
