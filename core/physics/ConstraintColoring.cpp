#include "ConstraintColoring.h"

#include <algorithm>
#include <array>
#include <unordered_map>

namespace telar::physics {

namespace {
std::uint64_t edgeKey(Index a, Index b) {
    if (a > b)
        std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
}
} // namespace

ConstraintColoring ConstraintColoring::build(std::span<const Index> a, std::span<const Index> b,
                                             std::size_t particleCount,
                                             std::span<const Cloth> cloths) {
    const std::size_t m = a.size();
    // Mirror maps of the particles (identity outside cloths).
    std::array<std::vector<Index>, 2> mirror;
    for (int axis = 0; axis < 2; ++axis) {
        auto& mp = mirror[axis];
        mp.resize(particleCount);
        for (std::size_t p = 0; p < particleCount; ++p)
            mp[p] = static_cast<Index>(p);
        for (const Cloth& c : cloths)
            for (int j = 0; j < c.height; ++j)
                for (int i = 0; i < c.width; ++i)
                    mp[c.global(i, j)] =
                        axis == 0 ? c.global(c.width - 1 - i, j) : c.global(i, c.height - 1 - j);
    }
    std::unordered_map<std::uint64_t, Index> byEdge;
    byEdge.reserve(m * 2);
    for (std::size_t k = 0; k < m; ++k)
        byEdge.emplace(edgeKey(a[k], b[k]), static_cast<Index>(k));

    // Orbits of constraints under the two mirrors; an orbit whose members share a
    // particle cannot go in one colour and is split into singletons.
    constexpr Index kNone = ~Index{0};
    std::vector<Index> orbitOf(m, kNone);
    std::vector<std::vector<Index>> orbits;
    orbits.reserve(m / 2 + 1);
    for (std::size_t k = 0; k < m; ++k) {
        if (orbitOf[k] != kNone)
            continue;
        std::vector<Index> orbit{static_cast<Index>(k)};
        for (std::size_t q = 0; q < orbit.size(); ++q)
            for (const auto& mp : mirror) {
                const Index e = orbit[q];
                const auto it = byEdge.find(edgeKey(mp[a[e]], mp[b[e]]));
                if (it != byEdge.end() && orbitOf[it->second] == kNone &&
                    std::find(orbit.begin(), orbit.end(), it->second) == orbit.end())
                    orbit.push_back(it->second);
            }
        std::vector<Index> ends;
        for (Index e : orbit) {
            ends.push_back(a[e]);
            ends.push_back(b[e]);
        }
        std::sort(ends.begin(), ends.end());
        const bool disjoint = std::adjacent_find(ends.begin(), ends.end()) == ends.end();
        if (disjoint) {
            for (Index e : orbit)
                orbitOf[e] = static_cast<Index>(orbits.size());
            orbits.push_back(std::move(orbit));
        } else {
            for (Index e : orbit) {
                orbitOf[e] = static_cast<Index>(orbits.size());
                orbits.push_back({e});
            }
        }
    }

    // Greedy colouring of the orbits, first fit: the colours in use at each particle are
    // kept as a bit set of 64-colour words.
    std::vector<std::vector<std::uint64_t>> used(particleCount);
    std::vector<Index> colourOf(orbits.size());
    std::size_t colourCount = 0;
    for (std::size_t o = 0; o < orbits.size(); ++o) {
        std::size_t c = 0;
        for (;; ++c) {
            const std::size_t w = c / 64;
            const std::uint64_t bit = std::uint64_t{1} << (c % 64);
            bool free = true;
            for (Index e : orbits[o])
                for (Index p : {a[e], b[e]})
                    if (w < used[p].size() && (used[p][w] & bit))
                        free = false;
            if (free)
                break;
        }
        colourOf[o] = static_cast<Index>(c);
        colourCount = std::max(colourCount, c + 1);
        for (Index e : orbits[o])
            for (Index p : {a[e], b[e]}) {
                if (used[p].size() <= c / 64)
                    used[p].resize(c / 64 + 1, 0);
                used[p][c / 64] |= std::uint64_t{1} << (c % 64);
            }
    }

    ConstraintColoring out;
    out.start.assign(colourCount + 1, 0);
    for (std::size_t k = 0; k < m; ++k)
        ++out.start[colourOf[orbitOf[k]] + 1];
    for (std::size_t c = 0; c < colourCount; ++c)
        out.start[c + 1] += out.start[c];
    out.order.resize(m);
    std::vector<Index> fill(out.start.begin(), out.start.end() - 1);
    for (std::size_t k = 0; k < m; ++k)
        out.order[fill[colourOf[orbitOf[k]]]++] = static_cast<Index>(k);
    return out;
}

} // namespace telar::physics
