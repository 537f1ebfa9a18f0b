#include "Force.h"

#include <algorithm>

namespace telar::physics {

bool Force::affects(int c) const {
    return clothFilter.empty() ||
           std::find(clothFilter.begin(), clothFilter.end(), c) != clothFilter.end();
}

} // namespace telar::physics
