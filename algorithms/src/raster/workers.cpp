// The kept threads of run_parallel (workers.h): started when first needed, then waiting on a
// condition variable for the next call, and joined when the program ends.
#include "workers.h"

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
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
        // Every part has returned before the job's captures go out of scope, also when one
        // threw (bad_alloc of a shadow map face): then the first exception is rethrown here.
        std::exception_ptr failed;
        try {
            job(0);
        } catch (...) {
            failed = std::current_exception();
        }
        std::unique_lock lock(mutex_);
        done_.wait(lock, [&] { return pending_ == 0; });
        job_ = nullptr;
        if (!failed) failed = std::exchange(error_, nullptr);
        error_ = nullptr;
        lock.unlock();
        if (failed) std::rethrow_exception(failed);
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
            std::exception_ptr failed;
            try {
                (*job)(part);
            } catch (...) {
                failed = std::current_exception();
            }
            lock.lock();
            if (failed && !error_) error_ = failed;
            if (--pending_ == 0) done_.notify_one();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::vector<std::thread> threads_;
    const PartJob* job_ = nullptr;
    std::exception_ptr error_;  // the first a kept thread caught in this call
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
    std::vector<std::exception_ptr> failed(static_cast<std::size_t>(parts));
    const auto guarded = [&](int part) {
        try {
            job(part);
        } catch (...) {
            failed[std::size_t(part)] = std::current_exception();
        }
    };
    std::vector<std::thread> threads;
    for (int part = 1; part < parts; ++part) threads.emplace_back(guarded, part);
    guarded(0);
    for (std::thread& t : threads) t.join();
    for (const std::exception_ptr& e : failed)
        if (e) std::rethrow_exception(e);
}

}  // namespace shadelab::detail
