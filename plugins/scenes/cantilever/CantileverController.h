#pragma once
#include "ClothSceneController.h"

#include <algorithm>
#include <vector>

namespace telar::scenes {

/// Slides the cantilever's strip over the platform's edge and back, one cell at a time.
///
/// The strip's columns lie at x = (i − (P − 1)) h + h/2 while its first P columns are held on
/// the platform: the last two pinned ones at ∓h/2 put the edge x = 0 midway between them, as
/// core/physics/Cantilever does, and the tip at (columns − P − 1/2) h. The grid's rest
/// spacing h is fixed when the scene is built, so a push that keeps the edge midway moves
/// the strip by a whole cell: "push-strip" unpins the last held column and moves the strip
/// by +h, "pull-strip" moves it by −h and holds the first free column flat on the platform.
/// Finer overhangs are the scene's `overhang` (a rebuild). "reset-strip" lays it flat again
/// at the overhang it was built with.
class CantileverController final : public ClothSceneController {
public:
    struct Strip {
        ClothId cloth;
        int columns = 0;
        int rows = 0;
        int pinnedColumns = 0; ///< P at the start
        double spacing = 0.0;  ///< h, along the strip (x), m
        std::vector<Vec3> start;
    };

    CantileverController(ParamValues values, Strip strip)
        : ClothSceneController(std::move(values)), strip_(std::move(strip)),
          pinned_(strip_.pinnedColumns) {}

    void update(SceneContext& s, double /*t*/, double /*dt*/) override {
        if (reset_) {
            reset_ = false;
            s.resetCloth(strip_.cloth, strip_.start.data(), static_cast<int>(strip_.start.size()));
            setPins(s, strip_.pinnedColumns);
        }
        const int target = std::clamp(pinned_ - pending_, 2, strip_.columns - 1);
        pending_ = 0;
        if (target == pinned_)
            return;
        // The whole strip slides by the change, at rest (pushed slowly, as by hand).
        std::vector<Vec3> x(strip_.start.size());
        if (!s.positions(strip_.cloth, x.data(), static_cast<int>(x.size())))
            return;
        const Vec3 by((pinned_ - target) * strip_.spacing, 0.0, 0.0);
        for (Vec3& p : x)
            p += by;
        // A column newly on the platform lies flat on it, where the start has it for that P.
        for (int i = pinned_; i < target; ++i)
            for (int j = 0; j < strip_.rows; ++j)
                x[index(i, j)] = platformPosition(i, j, target);
        s.resetCloth(strip_.cloth, x.data(), static_cast<int>(x.size()));
        setPins(s, target);
    }

    void action(SceneContext& /*s*/, const QString& id, bool on) override {
        if (!on)
            return;
        if (id == QLatin1String("push-strip"))
            ++pending_;
        else if (id == QLatin1String("pull-strip"))
            --pending_;
        else if (id == QLatin1String("reset-strip")) {
            reset_ = true;
            pending_ = 0;
        }
    }

    QVariantMap saveState() const override { return {{QStringLiteral("pinnedColumns"), pinned_}}; }
    void restoreState(SceneContext& s, const QVariantMap& state) override {
        pending_ = 0;
        reset_ = false;
        const int p = state.value(QStringLiteral("pinnedColumns"), strip_.pinnedColumns).toInt();
        setPins(s, std::clamp(p, 2, strip_.columns - 1));
    }

    /// Columns held on the platform now.
    int pinnedColumns() const { return pinned_; }

private:
    std::size_t index(int i, int j) const {
        return static_cast<std::size_t>(i + j * strip_.columns);
    }
    /// Where column i lies on the platform while the first p columns are held.
    Vec3 platformPosition(int i, int j, int p) const {
        const Vec3& at = strip_.start[index(i, j)];
        const double shift = (strip_.pinnedColumns - p) * strip_.spacing;
        return Vec3(at.x() + shift, at.y(), at.z());
    }
    void setPins(SceneContext& s, int p) {
        for (int i = 0; i < strip_.columns; ++i)
            for (int j = 0; j < strip_.rows; ++j)
                s.setPinned(strip_.cloth, {i, j}, i < p);
        pinned_ = p;
    }

    Strip strip_;
    int pinned_;      ///< P now
    int pending_ = 0; ///< pushes (> 0) or pulls (< 0) asked for since the last step
    bool reset_ = false;
};

} // namespace telar::scenes
