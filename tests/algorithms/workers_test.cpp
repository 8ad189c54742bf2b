// The kept threads of the rasterizer's parallel parts (algorithms/src/raster/workers.h): every
// part runs, and a part that throws is rethrown on the caller once all parts have returned, so
// a failed shadow-map face never leaves a thread working on a job that is gone.
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <catch2/catch.hpp>

#include "../../algorithms/src/raster/workers.h"

using shadelab::detail::run_parallel;

TEST_CASE("run_parallel runs every part, and rethrows a part's exception after all returned",
          "[raster][threads]") {
    for (int round = 0; round < 3; ++round) {  // the kept threads serve call after call
        std::atomic<int> ran{0}, finished{0};
        auto job = [&](int part) {
            ++ran;
            if (part == 1) throw std::runtime_error("part 1 failed");
            std::this_thread::sleep_for(std::chrono::milliseconds(20));  // outlive the throw
            ++finished;
        };
        CHECK_THROWS_WITH(run_parallel(3, job), "part 1 failed");
        CHECK(ran == 3);
        CHECK(finished == 2);  // parts 0 and 2 ran to their end before the call returned
        std::atomic<int> sum{0};
        auto add = [&](int part) { sum += part + 1; };
        run_parallel(4, add);
        CHECK(sum == 1 + 2 + 3 + 4);
    }
    auto caller_throws = [](int part) {
        if (part == 0) throw std::logic_error("part 0 failed");
    };
    CHECK_THROWS_AS(run_parallel(2, caller_throws), std::logic_error);
}
