#include "hydroleg/io/background_rows.h"

#include "hydroleg/io/file_write.h"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <stdexcept>

namespace hydroleg {

BackgroundRows::BackgroundRows(std::unique_ptr<RowSink> sink, std::size_t block_rows, std::size_t max_blocks)
    : sink_(std::move(sink)),
      columns_(sink_->columns()),
      block_rows_(std::max<std::size_t>(1, block_rows)),
      max_blocks_(std::max<std::size_t>(1, max_blocks)),
      path_(sink_->path()) {
    current_.reserve(columns_ * block_rows_);
    thread_ = std::thread([this] { run(); });
}

BackgroundRows::~BackgroundRows() {
    try {
        close();
    } catch (const std::exception&) {  // the owner that cared called close() itself
    }
}

void BackgroundRows::run() {
    sigset_t mask;  // the run's thread takes SIGINT and SIGTERM, and stops at its tick
    sigemptyset(&mask);
    sigaddset(&mask, SIGINT);
    sigaddset(&mask, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &mask, nullptr);
    std::vector<double> row(columns_);
    std::unique_lock<std::mutex> lock(mutex_);
    // `work` on the sink with the lock released, unless an earlier failure stopped the writing;
    // its error kept (the first one) and the sink's count of rows taken back under the lock
    const auto attempt = [&](auto work) {
        const bool failed = static_cast<bool>(failure_);
        lock.unlock();
        std::exception_ptr error;
        std::size_t written = 0;
        if (!failed) {
            try {
                work();
            } catch (...) {
                error = std::current_exception();
            }
            written = sink_->rowsWritten();
        }
        lock.lock();
        if (error && !failure_) failure_ = error;
        if (!failed) written_ = written;
    };
    for (;;) {
        to_writer_.wait(lock, [&] { return !queue_.empty() || stop_ || flush_asked_ > flush_done_; });
        if (!queue_.empty()) {  // after a failure the rest is dropped: the file keeps what it had
            Block block = std::move(queue_.front());
            queue_.pop_front();
            attempt([&] {
                for (std::size_t at = 0; at < block.size(); at += columns_) {
                    row.assign(block.begin() + at, block.begin() + at + columns_);
                    sink_->writeRow(row);
                }
            });
            block.clear();
            spare_.push_back(std::move(block));
            ++done_;
            to_run_.notify_all();
        } else if (flush_asked_ > flush_done_) {
            const std::size_t asked = flush_asked_;
            attempt([&] { sink_->flush(); });
            flush_done_ = asked;
            to_run_.notify_all();
        } else if (stop_) {
            return;
        }
    }
}

void BackgroundRows::rethrowFailure() {
    std::exception_ptr e;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        e = failure_;
    }
    if (e) std::rethrow_exception(e);
}

void BackgroundRows::queueCurrent() {
    if (current_.empty()) return;
    std::unique_lock<std::mutex> lock(mutex_);
    to_run_.wait(lock, [&] { return queued_ - done_ < max_blocks_; });
    queue_.push_back(std::move(current_));
    ++queued_;
    if (!spare_.empty()) {
        current_ = std::move(spare_.back());
        spare_.pop_back();
    } else {
        current_ = Block();
        current_.reserve(columns_ * block_rows_);
    }
    to_writer_.notify_one();
}

void BackgroundRows::writeRow(const std::vector<double>& row) {
    if (closed_) throw std::logic_error(path_ + ": a row after close");
    if (row.size() != columns_)
        throw std::invalid_argument(path_ + ": a row of " + std::to_string(row.size()) + " values, the table has " +
                                    std::to_string(columns_) + " columns");
    current_.insert(current_.end(), row.begin(), row.end());
    if (current_.size() >= columns_ * block_rows_) {
        rethrowFailure();  // once a block: the writer's error reaches the run within a block
        queueCurrent();
    }
}

void BackgroundRows::waitWritten() {
    queueCurrent();
    std::unique_lock<std::mutex> lock(mutex_);
    const std::size_t asked = ++flush_asked_;
    to_writer_.notify_one();
    to_run_.wait(lock, [&] { return done_ == queued_ && flush_done_ >= asked; });
}

void BackgroundRows::flush() {
    if (closed_) return rethrowFailure();
    waitWritten();
    rethrowFailure();
}

std::size_t BackgroundRows::rowsWritten() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return written_;
}

void BackgroundRows::close() {
    if (closed_) return rethrowFailure();
    closed_ = true;
    waitWritten();
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    to_writer_.notify_one();
    thread_.join();
    std::exception_ptr close_error;
    try {
        sink_->close();
    } catch (...) {
        close_error = std::current_exception();
    }
    written_ = sink_->rowsWritten();
    rethrowFailure();
    if (close_error) {
        failure_ = close_error;
        std::rethrow_exception(close_error);
    }
}

}  // namespace hydroleg
