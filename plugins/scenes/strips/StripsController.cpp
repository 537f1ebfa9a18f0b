#include "StripsController.h"

#include "sdk/ClothParams.h"

#include <algorithm>

namespace telar {

void StripsController::update(SceneContext& s, double /*t*/, double /*dt*/) {
    for (std::size_t k = 0; k < strips_.size(); ++k)
        for (int i = 0; i < strips_[k].columns; ++i) {
            const GridPoint p{i, 0};
            if (released_[k]) {
                s.setPinned(strips_[k].cloth, p, false); // its mass share back, once
            } else {
                s.setPinned(strips_[k].cloth, p, true);
                s.setVelocity(strips_[k].cloth, p, Vec3::Zero());
            }
        }
}

void StripsController::release(SceneContext& s, int count) {
    const int end = std::min(static_cast<int>(order_.size()), next_ + count);
    for (; next_ < end; ++next_)
        released_[static_cast<std::size_t>(order_[static_cast<std::size_t>(next_)])] = true;
    update(s, s.time(), 0.0);
}

void StripsController::action(SceneContext& s, const QString& id, bool on) {
    if (!on)
        return;
    if (id == QLatin1String("release"))
        release(s, batch_);
    else if (id == QLatin1String("release-all"))
        release(s, static_cast<int>(order_.size()));
}

bool StripsController::applyLive(SceneContext& s, const QString& key, const QVariant& v) {
    // The cloths' mass ("totalMass") is the host's: a strip released later gets its share of
    // the new mass.
    if (clothparams::applyLive(s, key, v))
        return true;
    if (key == QLatin1String("releaseBatch")) {
        batch_ = std::max(1, v.toInt());
        return true;
    }
    if (key == QLatin1String("floorFriction"))
        return s.setColliderFriction(floor_, v.toDouble());
    return false;
}

QVariantMap StripsController::saveState() const {
    return {{QStringLiteral("released"), next_}};
}

void StripsController::restoreState(SceneContext& s, const QVariantMap& state) {
    std::fill(released_.begin(), released_.end(), false);
    next_ = 0;
    release(s, std::max(0, state.value(QStringLiteral("released")).toInt()));
}

} // namespace telar
