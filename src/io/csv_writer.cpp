#include "hydroleg/io/csv_writer.h"

#include "hydroleg/io/file_write.h"
#include "hydroleg/io/number_format.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hydroleg {

namespace {
// Rows gather here and go to the OS in one write: 64 KiB is ~35 rows of the widest CSV.
constexpr std::size_t kBufferBytes = 1 << 16;
}  // namespace

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header)
    : path_(path), columns_(header.size()) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw WriteError(path, errno);
    buffer_.reserve(kBufferBytes + 4096);
    std::string line;
    for (std::size_t i = 0; i < header.size(); ++i) line += (i ? "," : "") + header[i];
    line += "\n";
    append(line.data(), line.size());
}

CsvWriter::~CsvWriter() {
    if (fd_ < 0) return;
    try {
        close();
    } catch (const WriteError&) {  // the owner that cared called close() itself
    }
}

// Nine significant digits ("%.9g", locale-free, byte-identical to std::to_chars(general, 9) in a
// third of its time: number_format.h); NaN and infinities read as nan/inf.
std::string CsvWriter::format(double v) {
    char buf[32];
    return std::string(buf, formatSignificant9(buf, v));
}

void CsvWriter::fail(int os_error) {
    error_ = std::strerror(os_error);
    throw WriteError(path_, error_);
}

void CsvWriter::append(const char* data, std::size_t size) {
    buffer_.append(data, size);
    if (buffer_.size() >= kBufferBytes) flush();
}

void CsvWriter::writeRow(const std::vector<double>& row) {
    if (!error_.empty()) throw WriteError(path_, error_);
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
    ++rows_buffered_;
    append(line_.data(), static_cast<std::size_t>(p - line_.data()));
}

void CsvWriter::flush() {
    if (!error_.empty()) throw WriteError(path_, error_);
    if (fd_ < 0 || buffer_.empty()) return;
    const std::size_t done = writeAll(fd_, buffer_.data(), buffer_.size());
    if (done == buffer_.size()) {
        committed_ += done;
        rows_committed_ += rows_buffered_;
        rows_buffered_ = 0;
        buffer_.clear();
        return;
    }
    const int err = errno;
    // keep the rows that went out whole; a row cut by the failure is taken back off the file
    const std::size_t last_newline = buffer_.rfind('\n', done == 0 ? 0 : done - 1);
    const std::size_t whole = (done == 0 || last_newline == std::string::npos) ? 0 : last_newline + 1;
    committed_ += whole;
    // the header is the buffer's first line until the first flush: it is no row
    const std::size_t lines = static_cast<std::size_t>(std::count(buffer_.begin(), buffer_.begin() + whole, '\n'));
    const bool header_here = committed_ == whole;
    rows_committed_ += header_here && lines > 0 ? lines - 1 : lines;
    rows_buffered_ = 0;
    if (::ftruncate(fd_, static_cast<off_t>(committed_)) != 0) {  // nothing more to do if it fails
    }
    buffer_.clear();
    fail(err);
}

void CsvWriter::close() {
    if (fd_ < 0) {
        if (!error_.empty()) throw WriteError(path_, error_);
        return;
    }
    try {
        flush();
    } catch (const WriteError&) {
        ::close(fd_);
        fd_ = -1;
        throw;
    }
    const int rc = ::close(fd_);
    fd_ = -1;
    if (rc != 0) fail(errno);
}

}  // namespace hydroleg
