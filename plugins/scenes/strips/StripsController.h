#pragma once
#include "sdk/ScenePlugin.h"

#include <vector>

namespace telar {

/// Lets the strips of the "strips" scene go (seed §5.5): each "release" unpins the next
/// batch of strips in the scene's release order, "release-all" the rest. A strip hangs by
/// its top row (pinned); releasing gives those particles back their mass. The
/// pinned/free state is re-applied in every update().
class StripsController final : public SceneController {
public:
    struct Strip {
        ClothId cloth;   ///< the strip
        int columns = 0; ///< its top row, the pinned one, is (0..columns-1, 0)
    };
    StripsController(std::vector<Strip> strips, std::vector<int> order, ColliderId floor, int batch)
        : strips_(std::move(strips)), order_(std::move(order)), floor_(floor), batch_(batch),
          released_(strips_.size(), false) {}

    void update(SceneContext& s, double t, double dt) override;
    void action(SceneContext& s, const QString& id, bool on) override;
    bool applyLive(SceneContext& s, const QString& key, const QVariant& v) override;
    QVariantMap saveState() const override;
    void restoreState(SceneContext& s, const QVariantMap& state) override;

    bool released(int strip) const { return released_[static_cast<std::size_t>(strip)]; }
    int releasedCount() const { return next_; }

private:
    void release(SceneContext& s, int count);

    std::vector<Strip> strips_;
    std::vector<int> order_; ///< strip indices in release order
    ColliderId floor_;
    int batch_;
    int next_ = 0; ///< strips released so far (a prefix of order_)
    std::vector<bool> released_;
};

} // namespace telar
