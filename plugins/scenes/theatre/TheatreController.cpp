#include "TheatreController.h"

#include "sdk/ClothParams.h"

#include <algorithm>
#include <cmath>

namespace telar {

void TheatreController::update(SceneContext& s, double /*t*/, double dt) {
    bool moving = false;
    for (const Half& h : halves_) {
        // Walk from the outer pin inwards: each pin's next position is bounded by its
        // outer neighbour's next position.
        double prevNext = h.outer;
        for (int k = 0; k < kPins; ++k) {
            const GridPoint p = h.pins[static_cast<std::size_t>(k)];
            if (!s.setPinned(h.cloth, p, true)) // pins stay pins, whatever happened before
                continue;
            const double q = h.inward * s.position(h.cloth, p).x();
            double next = q;
            if (k == 0) {
                next = h.outer;
            } else if (dt > 0.0) {
                const double segClosed = h.closedOffset[k] - h.closedOffset[k - 1];
                const double segOpen = h.openOffset[k] - h.openOffset[k - 1];
                const double step = kSpeedFactor[static_cast<std::size_t>(k)] * speed_ * dt;
                if (motion_ == Motion::Opening)
                    next = std::max(q - step, prevNext + segOpen);
                else if (motion_ == Motion::Closing)
                    next = std::min(q + step, prevNext + segClosed);
                // Never overshoot the neighbour limits in the other direction either.
                next = std::clamp(next, prevNext + segOpen, prevNext + segClosed);
            }
            const double vel = dt > 0.0 ? (next - q) / dt : 0.0;
            if (std::abs(next - q) > 1e-9)
                moving = true;
            s.setVelocity(h.cloth, p, Vec3(h.inward * vel, 0.0, 0.0));
            prevNext = next;
        }
    }
    if (!moving && dt > 0.0)
        motion_ = Motion::Still;
}

void TheatreController::action(SceneContext& s, const QString& id, bool on) {
    if (!on)
        return;
    if (id == QLatin1String("open"))
        motion_ = Motion::Opening;
    else if (id == QLatin1String("close"))
        motion_ = Motion::Closing;
    else if (id == QLatin1String("stop"))
        motion_ = Motion::Still;
    if (motion_ == Motion::Still)
        update(s, s.time(), 0.0);
}

bool TheatreController::applyLive(SceneContext& s, const QString& key, const QVariant& v) {
    if (clothparams::applyLive(s, key, v))
        return true;
    if (key == QLatin1String("pinSpeed")) {
        bool ok = false;
        const double x = v.toDouble(&ok);
        if (!ok || !(x >= 0.0))
            return false;
        speed_ = x;
        return true;
    }
    if (key == QLatin1String("floorFriction"))
        return s.setColliderFriction(floor_, v.toDouble());
    return false;
}

QVariantMap TheatreController::saveState() const {
    const char* names[] = {"still", "opening", "closing"};
    return {{QStringLiteral("motion"), QString::fromLatin1(names[static_cast<int>(motion_)])}};
}

void TheatreController::restoreState(SceneContext& s, const QVariantMap& state) {
    const QString m = state.value(QStringLiteral("motion")).toString();
    motion_ = m == QLatin1String("opening")   ? Motion::Opening
              : m == QLatin1String("closing") ? Motion::Closing
                                              : Motion::Still;
    update(s, s.time(), 0.0);
}

} // namespace telar
