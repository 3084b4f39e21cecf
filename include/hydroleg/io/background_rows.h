// Rows written on a thread of their own, so that formatting (the CSV's digits) and compression
// (HDF5's deflate) leave the simulation's thread: the run hands each row over as a copy into a
// block, and a writer thread feeds whole blocks to the file's RowSink.
//   - The queue is bounded (max_blocks blocks of block_rows rows): a writer slower than the run
//     holds the run back rather than growing memory.
//   - Nothing taken is lost: flush() and close() wait until every row taken is written.
//   - A failed write is kept and thrown again to the run at its next row or flush (the rows the
//     run handed over after the failure are not written): the run stops a few rows past it, and
//     rowsWritten() says what the file keeps.
// The writer thread blocks SIGINT and SIGTERM, which stay the run's (util/interrupt.h).
#pragma once

#include "hydroleg/io/row_sink.h"

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace hydroleg {

class BackgroundRows final : public RowSink {
public:
    explicit BackgroundRows(std::unique_ptr<RowSink> sink, std::size_t block_rows = 128, std::size_t max_blocks = 8);
    /// Closes without throwing (call close() to learn of a failure).
    ~BackgroundRows() override;
    BackgroundRows(const BackgroundRows&) = delete;
    BackgroundRows& operator=(const BackgroundRows&) = delete;

    void writeRow(const std::vector<double>& row) override;
    void flush() override;
    void close() override;
    std::size_t rowsWritten() const override;
    std::size_t columns() const override { return columns_; }
    const std::string& path() const override { return path_; }

private:
    using Block = std::vector<double>;  ///< rows back to back, columns_ values each
    void run();
    void queueCurrent();  ///< the partial block to the writer (mutex not held)
    void rethrowFailure();
    void waitWritten();

    std::unique_ptr<RowSink> sink_;
    const std::size_t columns_, block_rows_, max_blocks_;
    const std::string path_;
    Block current_;

    mutable std::mutex mutex_;
    std::condition_variable to_writer_, to_run_;
    std::deque<Block> queue_;
    std::vector<Block> spare_;       ///< written blocks, kept for reuse
    std::size_t queued_ = 0, done_ = 0;  ///< blocks handed over, blocks the writer finished
    std::size_t flush_asked_ = 0, flush_done_ = 0;
    std::size_t written_ = 0;        ///< the sink's rowsWritten() after its last block
    bool stop_ = false, closed_ = false;
    std::exception_ptr failure_;     ///< the writer's first error
    std::thread thread_;
};

}  // namespace hydroleg
