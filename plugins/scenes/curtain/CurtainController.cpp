#include "CurtainController.h"

#include "sdk/ClothParams.h"

namespace telar {

Vec3 CurtainController::controlForce() const {
    // The curtain hangs in the plane z = 0 and the sphere starts on the +z side, in front
    // of it: "forward" is towards the curtain (−z).
    Vec3 dir((right_ ? 1.0 : 0.0) - (left_ ? 1.0 : 0.0), 0.0,
             (back_ ? 1.0 : 0.0) - (forward_ ? 1.0 : 0.0));
    if (dir.squaredNorm() > 0.0)
        dir.normalize();
    Vec3 f = s_.pushForce * dir;
    if (up_)
        f.y() += s_.liftForce;
    return f;
}

void CurtainController::update(SceneContext& s, double /*t*/, double /*dt*/) {
    if (resetPending_) {
        s.setBodyPosition(s_.body, s_.start);
        s.setBodyVelocity(s_.body, Vec3::Zero());
        resetPending_ = false;
    }
    s.setBodyControlForce(s_.body, controlForce());
}

void CurtainController::action(SceneContext& s, const QString& id, bool on) {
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
    update(s, s.time(), 0.0);
}

bool CurtainController::applyLive(SceneContext& s, const QString& key, const QVariant& v) {
    if (clothparams::applyLive(s, key, v))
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
        s.setBodyDrag(s_.body, x);
    } else if (key == QLatin1String("floorFriction")) {
        s.setColliderFriction(s_.floor, x);
    } else {
        return false;
    }
    update(s, s.time(), 0.0);
    return true;
}

QVariantMap CurtainController::saveState() const {
    return {{QStringLiteral("forward"), forward_},
            {QStringLiteral("back"), back_},
            {QStringLiteral("left"), left_},
            {QStringLiteral("right"), right_},
            {QStringLiteral("up"), up_}};
}

void CurtainController::restoreState(SceneContext& s, const QVariantMap& state) {
    forward_ = state.value(QStringLiteral("forward")).toBool();
    back_ = state.value(QStringLiteral("back")).toBool();
    left_ = state.value(QStringLiteral("left")).toBool();
    right_ = state.value(QStringLiteral("right")).toBool();
    up_ = state.value(QStringLiteral("up")).toBool();
    resetPending_ = false;
    update(s, s.time(), 0.0);
}

} // namespace telar
