// model/worker_pool.h: every index runs exactly once per run, on any number of threads,
// run after run, and the pool's threads really take part.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "model/worker_pool.h"

namespace kinema {
namespace {

TEST(WorkerPool, EveryIndexRunsOnceInEveryRun)
{
    for (unsigned threads : {1u, 2u, 4u}) {
        WorkerPool pool(threads);
        EXPECT_EQ(pool.threads(), threads);
        for (int run = 0; run < 200; ++run) {
            const std::size_t n = static_cast<std::size_t>(run % 37);
            std::vector<std::atomic<int>> hits(n);
            pool.run(n, [&](std::size_t i) { hits[i].fetch_add(1); });
            for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << threads << " threads, run " << run;
        }
    }
}

TEST(WorkerPool, WorkRunsOnMoreThanTheCallersThread)
{
    WorkerPool pool(2);
    std::mutex mutex;
    std::set<std::thread::id> seen;
    std::atomic<int> waiting{0};
    // Two items that each wait for the other: only two threads can finish them.
    pool.run(2, [&](std::size_t) {
        {
            std::lock_guard lock(mutex);
            seen.insert(std::this_thread::get_id());
        }
        waiting.fetch_add(1);
        while (waiting.load() < 2) std::this_thread::yield();
    });
    EXPECT_EQ(seen.size(), 2u);
}

}  // namespace
}  // namespace kinema
