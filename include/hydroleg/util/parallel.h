// Independent simulation runs spread over worker threads (tune's grid, sweep's cells). Each job
// index runs at most once; `done` (if given) is called after each job with the count finished so
// far, from the worker that finished it. An exception thrown by a job (or by `done`) stops the
// workers from taking new jobs and is rethrown to the caller once every worker has stopped —
// never std::terminate; the first one thrown wins.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hydroleg {

inline void parallelFor(std::size_t jobs, int threads, const std::function<void(std::size_t)>& job,
                        const std::function<void(std::size_t)>& done = {}) {
    std::atomic<std::size_t> next{0}, finished{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto worker = [&] {
        for (std::size_t j = next++; j < jobs; j = next++) {
            try {
                job(j);
                const std::size_t d = ++finished;
                if (done) done(d);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(error_mutex);
                if (!error) error = std::current_exception();
                next = jobs;  // no new jobs; the others finish the one they hold
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace hydroleg
