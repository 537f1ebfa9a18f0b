#pragma once
#include "ParticleState.h"
#include "Types.h"

#include <cstdint>
#include <vector>

namespace telar::physics {

struct JacobianBlocks;

/// Stiffness and damping of one spring family. Hooke plus damping along the spring
/// axis (seed §3.7.2): f_a = (k (|d| - L0) + c (v_b - v_a)·d̂) d̂, d = x_b - x_a.
struct SpringParams {
    double stiffness = 100.0; ///< k, N/m
    double damping = 0.01;    ///< c, N·s/m (along the axis only)
};

/// All springs of a world, as parallel arrays (structure of arrays). Forces are computed
/// per spring into a scratch array and then gathered per particle through a CSR
/// adjacency, so the result is independent of the thread count bit for bit.
class SpringSet {
public:
    void add(Index a, Index b, double restLength, SpringKind kind, const SpringParams& p);
    std::size_t size() const { return a_.size(); }
    void clear();

    /// Must be called after the last add() and before accumulate(); cheap to call again.
    void finalize(std::size_t particleCount);

    /// f[i] += spring forces on particle i for state s.
    void accumulate(const StateView& s, std::span<Vec3> f) const;
    /// Adds -∂f/∂x and ∂f/∂v blocks (see JacobianBlocks) for implicit integration.
    void addJacobians(const StateView& s, JacobianBlocks& j) const;

    /// Sets stiffness/damping of every spring of one kind (a live edit).
    void setParams(SpringKind kind, const SpringParams& p);
    /// Sets stiffness/damping of spring s.
    void setParams(std::size_t s, const SpringParams& p) {
        k_[s] = p.stiffness;
        c_[s] = p.damping;
        ++revision_;
    }
    /// Largest strain (|d| - L0) / L0 over the springs of one kind, and where.
    double maxStrain(std::span<const Vec3> x, SpringKind kind, Index* springIndex = nullptr) const;
    /// Potential energy ½ k (|d| - L0)² summed.
    double potentialEnergy(std::span<const Vec3> x) const;

    Index endA(std::size_t s) const { return a_[s]; }
    Index endB(std::size_t s) const { return b_[s]; }
    double restLength(std::size_t s) const { return rest_[s]; }
    void setRestLength(std::size_t s, double l) {
        rest_[s] = l;
        ++revision_;
    }
    /// Changes with every add(), clear(), setParams() and setRestLength(), so solvers
    /// that cache per-spring values know when to refresh them.
    std::uint64_t revision() const { return revision_; }
    double stiffness(std::size_t s) const { return k_[s]; }
    double damping(std::size_t s) const { return c_[s]; }
    SpringKind kind(std::size_t s) const { return kind_[s]; }

private:
    std::vector<Index> a_, b_;  // 8 bytes per spring
    std::vector<double> rest_;  // L0, m
    std::vector<double> k_, c_; // N/m, N·s/m
    std::vector<SpringKind> kind_;
    // CSR adjacency: particle p's springs are adj_[start_[p] .. start_[p+1]), each encoded
    // as (spring index << 1) | (1 if p is end b).
    std::vector<Index> start_, adj_;
    mutable std::vector<Vec3> scratch_; // per-spring force on end a
    std::uint64_t revision_ = 0;
};

} // namespace telar::physics
