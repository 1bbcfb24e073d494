#include "model/worker_pool.h"

#include <algorithm>

namespace kinema {

WorkerPool::WorkerPool(unsigned threads)
{
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { serve(); });
}

WorkerPool::~WorkerPool()
{
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

// Takes indices until none are left; called with the mutex unlocked.
void WorkerPool::drain()
{
    for (;;) {
        std::size_t i;
        {
            std::lock_guard lock(mutex_);
            if (next_ >= count_) return;
            i = next_++;
        }
        (*work_)(i);
    }
}

void WorkerPool::serve()
{
    unsigned long seen = 0;
    for (;;) {
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            ++busy_;
        }
        drain();
        {
            std::lock_guard lock(mutex_);
            --busy_;
        }
        done_.notify_all();
    }
}

void WorkerPool::run(std::size_t n, const std::function<void(std::size_t)>& work)
{
    if (workers_.empty()) {
        for (std::size_t i = 0; i < n; ++i) work(i);
        return;
    }
    {
        std::lock_guard lock(mutex_);
        work_ = &work;
        next_ = 0;
        count_ = n;
        ++generation_;
    }
    wake_.notify_all();
    drain();
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0 && next_ >= count_; });
    work_ = nullptr;
}

}  // namespace kinema
