#include "CurtainController.h"

#include "plugin/ClothParams.h"

namespace telar {

physics::Vec3 CurtainController::controlForce() const {
    // The curtain hangs in the plane z = 0 and the sphere starts on the +z side, in front
    // of it: "forward" is towards the curtain (−z).
    physics::Vec3 dir((right_ ? 1.0 : 0.0) - (left_ ? 1.0 : 0.0), 0.0,
                      (back_ ? 1.0 : 0.0) - (forward_ ? 1.0 : 0.0));
    if (dir.squaredNorm() > 0.0)
        dir.normalize();
    physics::Vec3 f = s_.pushForce * dir;
    if (up_)
        f.y() += s_.liftForce;
    return f;
}

void CurtainController::update(physics::World& w, double /*t*/, double /*dt*/) {
    if (s_.body < 0 || s_.body >= static_cast<int>(w.bodies().size()))
        return;
    physics::Body& b = w.bodies()[static_cast<std::size_t>(s_.body)];
    if (resetPending_) {
        b.x = s_.start;
        b.v.setZero();
        resetPending_ = false;
    }
    b.controlForce = controlForce();
}

void CurtainController::action(physics::World& w, const QString& id, bool on) {
    if (id == QLatin1String("forward"))
        forward_ = on;
    else if (id == QLatin1String("back"))
        back_ = on;
    else if (id == QLatin1String("left"))
        left_ = on;
    else if (id == QLatin1String("right"))
        right_ = on;
    else if (id == QLatin1String("up"))
        up_ = on;
    else if (id == QLatin1String("reset-sphere") && on)
        resetPending_ = true;
    update(w, w.time(), 0.0);
}

bool CurtainController::applyLive(physics::World& w, const QString& key, const QVariant& v) {
    if (clothparams::applyLive(w, key, v))
        return true;
    bool ok = false;
    const double x = v.toDouble(&ok);
    if (!ok)
        return false;
    if (key == QLatin1String("pushForce")) {
        s_.pushForce = x;
    } else if (key == QLatin1String("liftForce")) {
        s_.liftForce = x;
    } else if (key == QLatin1String("sphereDrag")) {
        if (s_.body >= 0 && s_.body < static_cast<int>(w.bodies().size()))
            w.bodies()[static_cast<std::size_t>(s_.body)].drag = x;
    } else if (key == QLatin1String("floorFriction")) {
        for (const auto& c : w.colliders())
            if (auto* f = dynamic_cast<physics::FloorCollider*>(c.get()))
                f->friction = x;
    } else {
        return false;
    }
    update(w, w.time(), 0.0);
    return true;
}

QVariantMap CurtainController::saveState() const {
    return {{QStringLiteral("forward"), forward_},
            {QStringLiteral("back"), back_},
            {QStringLiteral("left"), left_},
            {QStringLiteral("right"), right_},
            {QStringLiteral("up"), up_}};
}

void CurtainController::restoreState(physics::World& w, const QVariantMap& s) {
    forward_ = s.value(QStringLiteral("forward")).toBool();
    back_ = s.value(QStringLiteral("back")).toBool();
    left_ = s.value(QStringLiteral("left")).toBool();
    right_ = s.value(QStringLiteral("right")).toBool();
    up_ = s.value(QStringLiteral("up")).toBool();
    resetPending_ = false;
    update(w, w.time(), 0.0);
}

} // namespace telar
