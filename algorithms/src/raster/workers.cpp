// The kept threads of run_parallel (workers.h): started when first needed, then waiting on a
// condition variable for the next call, and joined when the program ends.
#include "workers.h"

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace shadelab::detail {

namespace {

class Workers {
public:
    Workers() = default;
    Workers(const Workers&) = delete;
    Workers& operator=(const Workers&) = delete;
    ~Workers() {
        {
            const std::lock_guard lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        for (std::thread& t : threads_) t.join();
    }

    // Held by the render using the threads; another one meanwhile starts its own.
    std::mutex in_use;

    // Parts 1 … parts − 1 on the kept threads (thread k takes part k), part 0 here.
    void run(int parts, PartJob job) {
        {
            const std::lock_guard lock(mutex_);
            while (int(threads_.size()) < parts - 1) {
                const int part = int(threads_.size()) + 1;
                // A new thread waits for the call after the current one: this call.
                threads_.emplace_back([this, part, seen = generation_] { serve(part, seen); });
            }
            job_ = &job;
            parts_ = parts;
            pending_ = parts - 1;
            ++generation_;
        }
        wake_.notify_all();
        job(0);
        std::unique_lock lock(mutex_);
        done_.wait(lock, [&] { return pending_ == 0; });
        job_ = nullptr;
    }

private:
    void serve(int part, std::uint64_t seen) {
        std::unique_lock lock(mutex_);
        for (;;) {
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            if (part >= parts_) continue;  // a call with fewer parts than threads
            const PartJob* job = job_;
            lock.unlock();
            (*job)(part);
            lock.lock();
            if (--pending_ == 0) done_.notify_one();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::vector<std::thread> threads_;
    const PartJob* job_ = nullptr;
    int parts_ = 0, pending_ = 0;
    std::uint64_t generation_ = 0;
    bool stop_ = false;
};

Workers& kept_workers() {
    static Workers workers;
    return workers;
}

}  // namespace

void run_parallel(int parts, PartJob job) {
    if (parts <= 1) {
        job(0);
        return;
    }
    Workers& workers = kept_workers();
    if (std::unique_lock lock(workers.in_use, std::try_to_lock); lock) {
        workers.run(parts, job);
        return;
    }
    std::vector<std::thread> threads;
    for (int part = 1; part < parts; ++part) threads.emplace_back([&job, part] { job(part); });
    job(0);
    for (std::thread& t : threads) t.join();
}

}  // namespace shadelab::detail
