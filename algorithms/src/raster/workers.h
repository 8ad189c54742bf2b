// A few threads kept from render to render for its parallel parts (the shadow maps' faces,
// the bands of rows). Starting a thread costs tens of microseconds, and a
// frame of the head at 800 × 800 is a few milliseconds: a render that started its threads
// anew each time spent a part of every frame waiting for them.
#pragma once

#include <cstddef>

namespace shadelab::detail {

// A job for run_parallel: called once with each part number, from any thread.
class PartJob {
public:
    template <class F>
    PartJob(F& f)  // NOLINT: implicit, like a reference
        : object_(&f), call_([](void* o, int part) { (*static_cast<F*>(o))(part); }) {}
    void operator()(int part) const { call_(object_, part); }

private:
    void* object_;
    void (*call_)(void*, int);
};

// Runs job(0), …, job(parts − 1) at once and returns when all have returned: part 0 on the
// calling thread, the others on kept threads (started the first time they are needed). A
// part that throws does not stop the others: once all have returned, the first exception
// (by part number on own threads; the caller's first on kept ones) is rethrown here.
// Renders on several threads of the program at once are safe: while one
// render holds the kept threads, another starts its own for the time of the call.
void run_parallel(int parts, PartJob job);

}  // namespace shadelab::detail
