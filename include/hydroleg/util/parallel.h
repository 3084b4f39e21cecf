// Independent simulation runs spread over worker threads (tune's grid, sweep's cells). Each job
// index runs exactly once; `done` (if given) is called after each job with the count finished so
// far, from the worker that finished it.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace hydroleg {

inline void parallelFor(std::size_t jobs, int threads, const std::function<void(std::size_t)>& job,
                        const std::function<void(std::size_t)>& done = {}) {
    std::atomic<std::size_t> next{0}, finished{0};
    auto worker = [&] {
        for (std::size_t j = next++; j < jobs; j = next++) {
            job(j);
            const std::size_t d = ++finished;
            if (done) done(d);
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
}

}  // namespace hydroleg
