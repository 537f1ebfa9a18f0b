#pragma once
#include "ClothSceneController.h"

namespace telar::scenes {

/// "toggle-wind" of the row of flags (seed §5.1.2: a key subjects the flags to the wind).
/// Switching it on ramps the wind up again from calm over the wind's ramp-up time (the
/// seed's "viento gradual", §5.1). State is re-applied every step so that it survives a
/// rebuilt force list.
class FlagsController final : public ClothSceneController {
public:
    FlagsController(ParamValues values, bool windOn)
        : ClothSceneController(std::move(values)), on_(windOn) {}

    void update(physics::World& w, double /*t*/, double /*dt*/) override { apply(w); }
    void action(physics::World& w, const QString& id, bool on) override {
        if (id == QLatin1String("toggle-wind")) {
            if (on && !on_)
                rampStart_ = w.time();
            on_ = on;
            apply(w);
        }
    }
    QVariantMap saveState() const override {
        return {{QStringLiteral("windOn"), on_}, {QStringLiteral("rampStart"), rampStart_}};
    }
    void restoreState(physics::World& w, const QVariantMap& s) override {
        on_ = s.value(QStringLiteral("windOn"), true).toBool();
        rampStart_ = s.value(QStringLiteral("rampStart"), 0.0).toDouble();
        apply(w);
    }
    bool windOn() const { return on_; }
    std::optional<bool> toggleState(const QString& id) const override {
        if (id == QLatin1String("toggle-wind"))
            return on_;
        return std::nullopt;
    }

private:
    void apply(physics::World& w) const {
        setWindActive(w, on_);
        for (const auto& f : w.forces())
            if (auto* wind = dynamic_cast<physics::WindForce*>(f.get());
                wind && wind->params().rampStart != rampStart_) {
                physics::WindForce::Params p = wind->params();
                p.rampStart = rampStart_;
                wind->setParams(p);
            }
    }

    bool on_;
    double rampStart_ = 0.0; ///< s, when the wind was last switched on
};

} // namespace telar::scenes
