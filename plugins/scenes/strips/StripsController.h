#pragma once
#include "plugin/ScenePlugin.h"

#include <vector>

namespace telar {

/// Lets the strips of the "strips" scene go (seed §5.5): each "release" unpins the next
/// batch of strips in the scene's release order, "release-all" the rest. A strip hangs by
/// its top row (inverse mass 0); releasing gives those particles back their mass. The
/// pinned/free state is re-applied in every update().
class StripsController final : public SceneController {
public:
    struct Strip {
        std::vector<physics::Index> pins; ///< world indices of the top row
        double invMass = 0.0;             ///< 1/kg of each of its particles when free
    };
    StripsController(std::vector<Strip> strips, std::vector<int> order, int batch)
        : strips_(std::move(strips)), order_(std::move(order)), batch_(batch),
          released_(strips_.size(), false) {}

    void update(physics::World& w, double t, double dt) override;
    void action(physics::World& w, const QString& id, bool on) override;
    bool applyLive(physics::World& w, const QString& key, const QVariant& v) override;
    QVariantMap saveState() const override;
    void restoreState(physics::World& w, const QVariantMap& s) override;

    bool released(int strip) const { return released_[static_cast<std::size_t>(strip)]; }
    int releasedCount() const { return next_; }

private:
    void release(physics::World& w, int count);

    std::vector<Strip> strips_;
    std::vector<int> order_; ///< strip indices in release order
    int batch_;
    int next_ = 0; ///< strips released so far (a prefix of order_)
    std::vector<bool> released_;
};

} // namespace telar
