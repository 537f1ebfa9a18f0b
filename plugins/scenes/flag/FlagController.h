#pragma once
#include "ClothSceneController.h"

namespace telar::scenes {

/// The flag's "cut wind" (seed §5.1): while the key is held every wind force is off, so
/// the flag drops; on release the wind comes back at once. The state is re-applied every
/// step so that it survives a rebuilt force list.
class FlagController final : public ClothSceneController {
public:
    using ClothSceneController::ClothSceneController;

    void update(physics::World& w, double /*t*/, double /*dt*/) override {
        setWindActive(w, !cut_);
    }
    void action(physics::World& w, const QString& id, bool on) override {
        if (id == QLatin1String("cut-wind")) {
            cut_ = on;
            setWindActive(w, !cut_);
        }
    }
    QVariantMap saveState() const override { return {{QStringLiteral("windCut"), cut_}}; }
    void restoreState(physics::World& w, const QVariantMap& s) override {
        cut_ = s.value(QStringLiteral("windCut"), false).toBool();
        setWindActive(w, !cut_);
    }
    bool windCut() const { return cut_; }

private:
    bool cut_ = false;
};

} // namespace telar::scenes
