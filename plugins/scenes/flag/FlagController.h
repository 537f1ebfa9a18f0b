#pragma once
#include "ClothSceneController.h"
#include "SpringSchema.h"

namespace telar::scenes {

/// The flag's "cut wind" (seed §5.1): while the key is held every wind force is off, so
/// the flag drops; on release the wind comes back at once. The state is re-applied every
/// step so that it survives a rebuilt force list.
class FlagController final : public ClothSceneController {
public:
    using ClothSceneController::ClothSceneController;

    void update(SceneContext& s, double /*t*/, double /*dt*/) override { setWindActive(s, !cut_); }
    void action(SceneContext& s, const QString& id, bool on) override {
        if (id == QLatin1String("cut-wind")) {
            cut_ = on;
            setWindActive(s, !cut_);
        }
    }
    QVariantMap saveState() const override { return {{QStringLiteral("windCut"), cut_}}; }
    void restoreState(SceneContext& s, const QVariantMap& state) override {
        cut_ = state.value(QStringLiteral("windCut"), false).toBool();
        setWindActive(s, !cut_);
    }
    bool windCut() const { return cut_; }

private:
    bool cut_ = false;
};

} // namespace telar::scenes
