#include "Parallel.h"

#include <algorithm>
#include <atomic>

namespace telar::physics {

namespace {
std::atomic<int> gThreads{1};
}

void setThreadCount(int n) {
    gThreads = std::clamp(n, 1, 64);
}
int threadCount() {
    return gThreads;
}

} // namespace telar::physics
