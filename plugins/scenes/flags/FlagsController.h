#pragma once
#include "ClothSceneController.h"

namespace telar::scenes {

/// "toggle-wind" of the row of flags (seed §5.1.2: a key subjects the flags to the wind).
/// The on/off state is re-applied every step so that it survives a rebuilt force list.
class FlagsController final : public ClothSceneController {
public:
    FlagsController(ParamValues values, bool windOn)
        : ClothSceneController(std::move(values), QStringLiteral("totalMass")), on_(windOn) {}

    void update(physics::World& w, double /*t*/, double /*dt*/) override { setWindActive(w, on_); }
    void action(physics::World& w, const QString& id, bool on) override {
        if (id == QLatin1String("toggle-wind")) {
            on_ = on;
            setWindActive(w, on_);
        }
    }
    QVariantMap saveState() const override { return {{QStringLiteral("windOn"), on_}}; }
    void restoreState(physics::World& w, const QVariantMap& s) override {
        on_ = s.value(QStringLiteral("windOn"), true).toBool();
        setWindActive(w, on_);
    }
    bool windOn() const { return on_; }

private:
    bool on_;
};

} // namespace telar::scenes
