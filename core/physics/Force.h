#pragma once
#include "Cloth.h"
#include "ParticleState.h"
#include "Types.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace telar::physics {

/// A 3×3 block of a sparse Jacobian, at block row i, column j.
struct Block3 {
    Index i, j;
    Mat3 m;
};

/// Force Jacobians for implicit integration (Baraff & Witkin 1998): dfdx holds ∂f/∂x,
/// dfdv holds ∂f/∂v, both as lists of blocks that are summed where they repeat.
struct JacobianBlocks {
    std::vector<Block3> dfdx;
    std::vector<Block3> dfdv;
    void clear() {
        dfdx.clear();
        dfdv.clear();
    }
};

/// What a force may read besides the state: the world's cloth topology.
struct ForceContext {
    std::span<const Cloth> cloths;
};

/// An external force field. It accumulates forces for a given state (x, v, t) and must not
/// mutate particles, so that multi-stage integrators (RK4) can evaluate it at intermediate
/// states. It may add its Jacobians for implicit integration.
class Force {
public:
    virtual ~Force() = default;

    /// Stable type id, e.g. "gravity", "wind": lets scene controllers find their forces.
    virtual std::string kind() const = 0;

    /// f[i] += force on particle i. Pinned particles may receive forces; they are ignored.
    virtual void accumulate(const StateView& s, const ForceContext& ctx,
                            std::span<Vec3> f) const = 0;

    /// Whether addJacobians() adds anything (false: treated as explicit in implicit solvers).
    virtual bool hasJacobians() const { return false; }
    virtual void addJacobians(const StateView& /*s*/, const ForceContext& /*ctx*/,
                              JacobianBlocks& /*j*/) const {}

    /// The uniform acceleration this field gives rigid bodies (gravity), m/s²; false = none.
    virtual bool bodyAcceleration(Vec3* /*a*/) const { return false; }

    /// A named control value sent by a scene (SceneContext::setForceControl); false = unknown.
    virtual bool setControl(std::string_view /*key*/, double /*value*/) { return false; }

    /// Inactive forces are skipped (e.g. the flag's "cut wind" action).
    bool isActive() const { return active_; }
    void setActive(bool on) { active_ = on; }

    /// Optional restriction to some cloths (indices); empty = all cloths.
    std::vector<int> clothFilter;

protected:
    /// true when cloth c (index in ctx.cloths) is affected.
    bool affects(int c) const;
    /// Calls fn(begin, end) for each particle range this force acts on: all n particles,
    /// or the ranges of the cloths in clothFilter.
    template <class Fn> void forEachRange(const ForceContext& ctx, std::size_t n, Fn&& fn) const {
        if (clothFilter.empty()) {
            fn(std::size_t{0}, n);
            return;
        }
        for (int c : clothFilter)
            if (c >= 0 && static_cast<std::size_t>(c) < ctx.cloths.size())
                fn(std::size_t{ctx.cloths[c].first},
                   std::size_t{ctx.cloths[c].first} + ctx.cloths[c].count());
    }

private:
    bool active_ = true;
};

} // namespace telar::physics
