#pragma once
#include <cstddef>

namespace telar::physics {

/// Number of threads the physics hot loops may use (1 = serial). Results do not depend
/// on it: every parallel loop writes disjoint outputs in a fixed order.
void setThreadCount(int n);
int threadCount();

/// Loops below this many items run serially: a parallel region costs a few microseconds.
inline constexpr std::size_t kParallelThreshold = 4096;

} // namespace telar::physics

#if defined(TELAR_HAVE_OPENMP)
// The pragma text is built by stringizing (#x) so that the loop count argument is
// substituted: a macro parameter written inside a string literal given to _Pragma is not,
// and `(n)` would silently refer to whatever `n` is in scope at the call site.
#define TELAR_PRAGMA(x) _Pragma(#x)
#define TELAR_PARALLEL_FOR(n)                                                                      \
    TELAR_PRAGMA(omp parallel for schedule(static)                                                 \
                     if ((n) >= ::telar::physics::kParallelThreshold &&                            \
                         ::telar::physics::threadCount() > 1)                                      \
                         num_threads(::telar::physics::threadCount()))
#else
#define TELAR_PARALLEL_FOR(n)
#endif
