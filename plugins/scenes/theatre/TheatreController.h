#pragma once
#include "sdk/ScenePlugin.h"

#include <array>
#include <vector>

namespace telar {

/// Opens and closes the two halves of the theatre curtain (seed §5.4). Each half hangs
/// from five pins; on "open" (based on the left half) the outermost pin stays, the second
/// moves at v, the third at 2v, the fourth at 4v and the fifth at 8v, mirrored for the
/// right half. Pins are kinematic particles (inverse mass 0) that move with their
/// velocity, so every update() sets those velocities for the coming dt.
///
/// The seed's speeds alone would make the fast inner pins overtake the slower outer ones,
/// and when closing pull the cloth between two pins far beyond its length. So each pin's
/// gap to its outer neighbour is kept between the open and the closed spacing: a pin that
/// reaches the limit travels on with its neighbour, and the curtain gathers from the
/// centre outwards like a real one. When every pin has reached its limit the motion stops.
class TheatreController final : public SceneController {
public:
    static constexpr int kPins = 5;
    /// Speed of pin k in units of v (seed §5.4): 0, v, 2v, 4v, 8v.
    static constexpr std::array<double, kPins> kSpeedFactor{0.0, 1.0, 2.0, 4.0, 8.0};

    struct Half {
        ClothId cloth;                       ///< the half
        std::array<GridPoint, kPins> pins{}; ///< its pinned particles, outer → inner
        double inward = 1.0; ///< +1: closing moves towards +x (left half), −1: right half
        double outer = 0.0;  ///< inward coordinate (inward · x) of the fixed outer pin, m
        std::array<double, kPins> closedOffset{}; ///< pin k's inward offset from the outer
                                                  ///< pin when closed, m
        std::array<double, kPins> openOffset{};   ///< … and when open, m
    };
    enum class Motion { Still, Opening, Closing };

    TheatreController(std::vector<Half> halves, ColliderId floor, double speed)
        : halves_(std::move(halves)), floor_(floor), speed_(speed) {}

    void update(SceneContext& s, double t, double dt) override;
    void action(SceneContext& s, const QString& id, bool on) override;
    bool applyLive(SceneContext& s, const QString& key, const QVariant& v) override;
    QVariantMap saveState() const override;
    void restoreState(SceneContext& s, const QVariantMap& state) override;

    Motion motion() const { return motion_; }

private:
    std::vector<Half> halves_;
    ColliderId floor_;
    double speed_; ///< v, m/s
    Motion motion_ = Motion::Still;
};

} // namespace telar
