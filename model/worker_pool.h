#pragma once
// A fixed set of worker threads for frames of independent work (many characters playing
// their own PlaybackContext, model/playback.h). run(n, work) calls work(i) once for each
// i in [0, n) on the pool's threads and the caller's, and returns when all are done.
// std::thread only: model/ stays free of Qt.
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace kinema {

class WorkerPool {
public:
    // `threads` in all, the caller's included; 0 means std::thread::hardware_concurrency().
    explicit WorkerPool(unsigned threads = 0);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }
    void run(std::size_t n, const std::function<void(std::size_t)>& work);

private:
    void serve();
    void drain();

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(std::size_t)>* work_ = nullptr;
    std::size_t next_ = 0, count_ = 0, busy_ = 0;
    unsigned long generation_ = 0;
    bool stop_ = false;
};

}  // namespace kinema
