// The writer thread hands every row to its sink in order and loses none at a flush or a close;
// a sink's failure reaches the run within a block, and the count of rows written is the sink's.
#include "hydroleg/io/background_rows.h"
#include "hydroleg/io/file_write.h"

#include <doctest/doctest.h>

#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace hydroleg;

namespace {

/// Keeps the rows it is given; fails (WriteError) on row `fail_at` when that is set, and then on
/// every later call, as the CSV writer does. Slow on purpose when `delay` is set, so that the
/// queue fills and the run must wait.
struct RecordingSink final : RowSink {
    explicit RecordingSink(std::size_t cols, long fail_at = -1, bool delay = false)
        : cols_(cols), fail_at_(fail_at), delay_(delay) {}
    void writeRow(const std::vector<double>& row) override {
        if (failed_ || (fail_at_ >= 0 && static_cast<long>(rows->size()) == fail_at_))
            failed_ = true, throw WriteError(path_, "No space left on device");
        if (delay_) std::this_thread::sleep_for(std::chrono::microseconds(50));
        rows->push_back(row);
    }
    void flush() override {
        if (failed_) throw WriteError(path_, "No space left on device");
        ++*flushes;
    }
    void close() override {
        if (failed_) throw WriteError(path_, "No space left on device");
        *closed = true;
    }
    std::size_t rowsWritten() const override { return rows->size(); }
    std::size_t columns() const override { return cols_; }
    const std::string& path() const override { return path_; }

    std::shared_ptr<std::vector<std::vector<double>>> rows = std::make_shared<std::vector<std::vector<double>>>();
    std::shared_ptr<int> flushes = std::make_shared<int>(0);
    std::shared_ptr<bool> closed = std::make_shared<bool>(false);

private:
    std::size_t cols_;
    long fail_at_;
    bool delay_;
    bool failed_ = false;
    std::string path_ = "/test/rows.csv";
};

std::vector<double> rowOf(std::size_t k, std::size_t cols) {
    std::vector<double> r(cols);
    for (std::size_t c = 0; c < cols; ++c) r[c] = static_cast<double>(k) + 0.001 * static_cast<double>(c);
    return r;
}

}  // namespace

TEST_CASE("BackgroundRows: every row reaches the sink in order, through a full queue, a flush mid-block and close") {
    auto sink = std::make_unique<RecordingSink>(3, -1, true);
    auto rows = sink->rows;
    auto flushes = sink->flushes;
    auto closed = sink->closed;
    BackgroundRows out(std::move(sink), 4, 2);  // 2 blocks of 4 rows: the slow sink makes the run wait
    for (std::size_t k = 0; k < 7; ++k) out.writeRow(rowOf(k, 3));
    out.flush();  // 7 = a block and 3 rows of the next: all of them written, then the sink flushed
    REQUIRE(rows->size() == 7);
    CHECK(*flushes == 1);
    CHECK(out.rowsWritten() == 7);
    for (std::size_t k = 7; k < 103; ++k) out.writeRow(rowOf(k, 3));
    out.close();
    CHECK(*closed);
    REQUIRE(rows->size() == 103);
    for (std::size_t k = 0; k < rows->size(); ++k) CHECK((*rows)[k] == rowOf(k, 3));
    CHECK(out.rowsWritten() == 103);
    CHECK_NOTHROW(out.close());  // idempotent
}

TEST_CASE("BackgroundRows: a row of the wrong width is refused at once, before any thread sees it") {
    BackgroundRows out(std::make_unique<RecordingSink>(3), 4, 2);
    CHECK_THROWS_AS(out.writeRow({1.0, 2.0}), std::invalid_argument);
    out.writeRow({1.0, 2.0, 3.0});
    out.close();
    CHECK(out.rowsWritten() == 1);
}

TEST_CASE("BackgroundRows: the sink's failure is thrown to the run within a block, and at flush and close") {
    auto sink = std::make_unique<RecordingSink>(2, 10);  // row 10 fails
    auto rows = sink->rows;
    BackgroundRows out(std::move(sink), 4, 2);
    std::size_t taken = 0;
    bool thrown = false;
    try {
        for (; taken < 1000; ++taken) out.writeRow(rowOf(taken, 2));
    } catch (const WriteError& e) {
        thrown = true;
        CHECK(e.why() == "No space left on device");
        CHECK(e.path() == "/test/rows.csv");
    }
    REQUIRE(thrown);
    // the run learns of it within the queue's length past the failing row's block (rows 8-11):
    // 2 blocks of 4 queued behind it and the block being filled, whose last row (23) throws
    CHECK(taken >= 10);
    CHECK(taken <= 12 + 3 * 4 - 1);
    CHECK_THROWS_AS(out.flush(), WriteError);
    CHECK_THROWS_AS(out.close(), WriteError);
    CHECK_THROWS_AS(out.close(), WriteError);  // every later call says so again
    CHECK(rows->size() == 10);
    CHECK(out.rowsWritten() == 10);  // what the file keeps, not what the run handed over
}

TEST_CASE("BackgroundRows: destroyed without close, it writes every row and does not throw") {
    auto sink = std::make_unique<RecordingSink>(1);
    auto rows = sink->rows;
    auto closed = sink->closed;
    {
        BackgroundRows out(std::move(sink), 8, 2);
        for (int k = 0; k < 50; ++k) out.writeRow({double(k)});
    }
    CHECK(rows->size() == 50);
    CHECK(*closed);
}
