#include "StripsController.h"

#include "plugin/ClothParams.h"

#include <algorithm>

namespace telar {

void StripsController::update(physics::World& w, double /*t*/, double /*dt*/) {
    auto& s = w.state();
    for (std::size_t k = 0; k < strips_.size(); ++k)
        for (physics::Index p : strips_[k].pins) {
            if (p >= s.size())
                continue;
            if (released_[k]) {
                if (s.invMass[p] == 0.0)
                    s.invMass[p] = strips_[k].invMass;
            } else {
                s.invMass[p] = 0.0;
                s.v[p].setZero();
            }
        }
}

void StripsController::release(physics::World& w, int count) {
    const int end = std::min(static_cast<int>(order_.size()), next_ + count);
    for (; next_ < end; ++next_)
        released_[static_cast<std::size_t>(order_[static_cast<std::size_t>(next_)])] = true;
    update(w, w.time(), 0.0);
}

void StripsController::action(physics::World& w, const QString& id, bool on) {
    if (!on)
        return;
    if (id == QLatin1String("release"))
        release(w, batch_);
    else if (id == QLatin1String("release-all"))
        release(w, static_cast<int>(order_.size()));
}

bool StripsController::applyLive(physics::World& w, const QString& key, const QVariant& v) {
    if (clothparams::applyLive(w, key, v)) {
        // A strip's particles get their mass back when released: keep it current (strip k
        // is cloth k).
        if (key == QLatin1String("totalMass"))
            for (std::size_t k = 0; k < strips_.size() && k < w.cloths().size(); ++k)
                strips_[k].invMass = static_cast<double>(w.cloths()[k].count()) / v.toDouble();
        return true;
    }
    if (key == QLatin1String("releaseBatch")) {
        batch_ = std::max(1, v.toInt());
        return true;
    }
    if (key == QLatin1String("floorFriction")) {
        for (const auto& c : w.colliders())
            if (auto* f = dynamic_cast<physics::FloorCollider*>(c.get()))
                f->friction = v.toDouble();
        return true;
    }
    return false;
}

QVariantMap StripsController::saveState() const {
    return {{QStringLiteral("released"), next_}};
}

void StripsController::restoreState(physics::World& w, const QVariantMap& s) {
    std::fill(released_.begin(), released_.end(), false);
    next_ = 0;
    release(w, std::max(0, s.value(QStringLiteral("released")).toInt()));
}

} // namespace telar
