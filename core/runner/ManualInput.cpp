#include "ManualInput.h"

#include "physics/World.h"
#include "sdk/SceneView.h"

#include <QCoreApplication>

#include <algorithm>

namespace telar {

namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("ManualInput", s);
}

/// Whether (cloth, column, row) is a particle of w; else a message naming what is there.
Status checkParticle(const physics::World& w, int cloth, int column, int row, const QString& path) {
    const int n = static_cast<int>(w.cloths().size());
    if (cloth < 0 || cloth >= n)
        return Failure{
            n == 0
                ? tr("%1.cloth: %2 is not a cloth of the scene (it has none)").arg(path).arg(cloth)
                : tr("%1.cloth: %2 is not a cloth of the scene (cloths 0 to %3)")
                      .arg(path)
                      .arg(cloth)
                      .arg(n - 1)};
    const physics::Cloth& c = w.cloths()[static_cast<std::size_t>(cloth)];
    if (column < 0 || column >= c.width)
        return Failure{tr("%1.column: %2 is outside cloth %3 (columns 0 to %4)")
                           .arg(path)
                           .arg(column)
                           .arg(cloth)
                           .arg(c.width - 1)};
    if (row < 0 || row >= c.height)
        return Failure{tr("%1.row: %2 is outside cloth %3 (rows 0 to %4)")
                           .arg(path)
                           .arg(row)
                           .arg(cloth)
                           .arg(c.height - 1)};
    return Status::success();
}

physics::Index particleOf(const physics::World& w, int cloth, int column, int row) {
    return w.cloths()[static_cast<std::size_t>(cloth)].global(column, row);
}

} // namespace

Status ManualInput::checkGrab(const DragEvent& e, const physics::World& w, const QString& path) {
    if (e.kind != DragEvent::Kind::Grab)
        return Status::success();
    return checkParticle(w, e.cloth, e.column, e.row, path);
}

Status ManualInput::check(const SceneDescription& d, const physics::World& w) {
    for (qsizetype k = 0; k < d.pins.size(); ++k) {
        const PinEdit& p = d.pins[k];
        if (Status s =
                checkParticle(w, p.cloth, p.column, p.row, QStringLiteral("pins[%1]").arg(k));
            !s)
            return s;
    }
    for (qsizetype k = 0; k < d.drags.size(); ++k)
        if (Status s = checkGrab(d.drags[k], w, QStringLiteral("drags[%1]").arg(k)); !s)
            return s;
    return Status::success();
}

void ManualInput::install(physics::World& w, SceneContext& ctx, const SceneDescription& d) {
    base_ = w.state().invMass;
    applied_.clear();
    held_ = Held{};
    queue_.clear();
    log_.clear();
    scripted_.clear();
    for (const DragEvent& e : d.drags)
        scripted_.push_back({e, false});
    for (Timed& t : scheduled_)
        t.fired = false;
    applyPins(w, ctx, d.pins);
}

void ManualInput::applyPins(physics::World& w, SceneContext& ctx, const QList<PinEdit>& pins) {
    std::map<physics::Index, bool> want;
    std::map<physics::Index, PinEdit> where;
    for (const PinEdit& p : pins) {
        if (!checkParticle(w, p.cloth, p.column, p.row, QString()))
            continue; // check() refused these before; a live edit never gets here with one
        const physics::Index i = particleOf(w, p.cloth, p.column, p.row);
        want[i] = p.pinned;
        where[i] = p;
    }
    physics::ParticleState& s = w.state();
    auto pin = [&](physics::Index i) {
        if (held_.active && held_.particle == i) {
            held_.invMass = 0.0; // stays where it is let go
            return;
        }
        s.invMass[i] = 0.0;
        s.v[i].setZero();
    };
    auto unpin = [&](physics::Index i, const PinEdit& p) {
        double& inv = held_.active && held_.particle == i ? held_.invMass : s.invMass[i];
        if (i < base_.size() && base_[i] > 0.0) {
            inv = base_[i];
        } else if (inv == 0.0) {
            // Pinned by the scene: its share of the cloth's mass, as the scene would give it.
            const double saved = s.invMass[i];
            ctx.setPinned(ctx.cloth(p.cloth), GridPoint{p.column, p.row}, false);
            inv = s.invMass[i];
            if (held_.active && held_.particle == i)
                s.invMass[i] = saved;
        }
    };
    // Particles no longer edited go back to the scene's own state.
    for (const auto& [i, pinned] : applied_) {
        if (want.count(i))
            continue;
        if (i >= base_.size())
            continue;
        if (base_[i] == 0.0) {
            pin(i);
        } else {
            double& inv = held_.active && held_.particle == i ? held_.invMass : s.invMass[i];
            inv = base_[i];
        }
    }
    for (const auto& [i, pinned] : want) {
        const auto old = applied_.find(i);
        if (old != applied_.end() && old->second == pinned)
            continue; // unchanged: a pin keeps the place it was set at
        if (pinned)
            pin(i);
        else
            unpin(i, where[i]);
    }
    applied_ = std::move(want);
}

void ManualInput::schedule(const DragEvent& e) {
    const auto at = std::upper_bound(scheduled_.begin(), scheduled_.end(), e.time,
                                     [](double t, const Timed& x) { return t < x.event.time; });
    scheduled_.insert(at, Timed{e, false});
}

void ManualInput::release(physics::World& w) {
    if (!held_.active)
        return;
    physics::ParticleState& s = w.state();
    s.invMass[held_.particle] = held_.invMass;
    if (held_.invMass == 0.0) // a pin that was moved stays where it was let go
        s.v[held_.particle].setZero();
    held_.active = false;
}

void ManualInput::fire(physics::World& w, const DragEvent& e) {
    switch (e.kind) {
    case DragEvent::Kind::Grab: {
        if (!checkParticle(w, e.cloth, e.column, e.row, QString()))
            return;
        release(w);
        held_.active = true;
        held_.particle = particleOf(w, e.cloth, e.column, e.row);
        held_.invMass = w.state().invMass[held_.particle];
        held_.target = e.target;
        break;
    }
    case DragEvent::Kind::Move:
        held_.target = e.target;
        break;
    case DragEvent::Kind::Release:
        release(w);
        break;
    }
}

void ManualInput::beforeStep(physics::World& w, double t, double dt, double eps) {
    for (Timed& x : scripted_)
        if (!x.fired && x.event.time <= t + eps) {
            x.fired = true;
            fire(w, x.event);
        }
    for (Timed& x : scheduled_)
        if (!x.fired && x.event.time <= t + eps) {
            x.fired = true;
            fire(w, x.event);
            DragEvent logged = x.event;
            logged.time = t;
            log_.push_back(logged);
        }
    for (DragEvent& e : queue_) {
        fire(w, e);
        e.time = t;
        log_.push_back(e);
    }
    queue_.clear();
    if (!held_.active || !(dt > 0.0))
        return;
    // Held like a moving pin: it reaches the target within this step, no faster than
    // kDragSpeed.
    physics::ParticleState& s = w.state();
    const physics::Index i = held_.particle;
    s.invMass[i] = 0.0;
    physics::Vec3 v = (held_.target - s.x[i]) / dt;
    const double speed = v.norm();
    if (speed > kDragSpeed)
        v *= kDragSpeed / speed;
    s.v[i] = v;
}

} // namespace telar
