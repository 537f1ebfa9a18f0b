#include "VortexForcePlugin.h"

#include <Eigen/Geometry> // Vec3::cross (sdk/Math.h brings Eigen/Core only)

#include <algorithm>
#include <cmath>

namespace telar::examples {

ParamSchema VortexForcePlugin::schema() const {
    ParamSchema s;
    const QString group = tr("Vortex");
    s.addVec3(QStringLiteral("center"), tr("Centre"), group, Vec3(0, 0, 0), -100.0, 100.0,
              QStringLiteral("m"), tr("A point on the vortex axis."), ApplyMode::Forces);
    s.addVec3(QStringLiteral("axis"), tr("Axis"), group, Vec3(0, 1, 0), -1.0, 1.0, {},
              tr("Direction the air turns about (right hand); need not be unit length."),
              ApplyMode::Forces);
    s.addDouble(QStringLiteral("maxSpeed"), tr("Peak speed"), group, 4.0, 0.0, 100.0,
                QStringLiteral("m/s"), tr("Speed of the air at the edge of the core."),
                ApplyMode::Forces)
        .step = 0.5;
    s.addDouble(QStringLiteral("coreRadius"), tr("Core radius"), group, 0.5, 0.01, 100.0,
                QStringLiteral("m"), tr("Inside it the air turns like a solid disc."),
                ApplyMode::Forces)
        .step = 0.1;
    s.addDouble(QStringLiteral("updraft"), tr("Updraft"), group, 0.5, -50.0, 50.0,
                QStringLiteral("m/s"), tr("Speed of the air along the axis."), ApplyMode::Forces)
        .step = 0.1;
    s.addDouble(QStringLiteral("coupling"), tr("Coupling"), group, 1.0, 0.0, 100.0,
                QStringLiteral("1/s"),
                tr("k in f = m k (w_air − v): how fast the cloth takes up the air's velocity."),
                ApplyMode::Forces)
        .step = 0.1;
    return s;
}

namespace {

/// The field itself. accumulate() only adds to f: it may be called several times per step
/// (RK4's stages), so it keeps no state that the call changes.
class VortexField final : public ForceField {
public:
    VortexField(const Vec3& center, const Vec3& axis, double maxSpeed, double coreRadius,
                double updraft, double coupling)
        : center_(center), axis_(axis.normalized()), maxSpeed_(maxSpeed), coreRadius_(coreRadius),
          updraft_(updraft), coupling_(coupling) {}

    void accumulate(const ForceInput& in, Vec3* f) const override {
        for (int i = 0; i < in.count; ++i) {
            if (in.invMass[i] <= 0.0)
                continue; // pinned: forces do not move it
            const Vec3 d = in.x[i] - center_;
            const Vec3 radial = d - d.dot(axis_) * axis_;
            const double r = radial.norm();
            Vec3 air = updraft_ * axis_;
            if (r > 1e-9) {
                const double speed =
                    r < coreRadius_ ? maxSpeed_ * r / coreRadius_ : maxSpeed_ * coreRadius_ / r;
                air += speed * axis_.cross(radial / r);
            }
            f[i] += (coupling_ / in.invMass[i]) * (air - in.v[i]);
        }
    }

    /// A scene may change the peak speed as it runs (SceneContext::setForceControl).
    bool setControl(const QString& key, double value) override {
        if (key != QLatin1String("maxSpeed"))
            return false;
        maxSpeed_ = std::max(0.0, value);
        return true;
    }

private:
    Vec3 center_;
    Vec3 axis_; ///< unit
    double maxSpeed_;
    double coreRadius_;
    double updraft_;
    double coupling_;
};

} // namespace

bool VortexForcePlugin::create(const ParamValues& v, quint64 /*seed*/, ForceSink& out) const {
    const Vec3 axis = paramVec3(v, QStringLiteral("axis"));
    if (axis.norm() < 1e-6) {
        // A refusal is a message, never an exception: the host shows it with the force.
        out.fail(tr("axis: (0, 0, 0) has no direction"));
        return false;
    }
    out.field(new VortexField(
        paramVec3(v, QStringLiteral("center")), axis, paramDouble(v, QStringLiteral("maxSpeed")),
        paramDouble(v, QStringLiteral("coreRadius")), paramDouble(v, QStringLiteral("updraft")),
        paramDouble(v, QStringLiteral("coupling"))));
    return true;
}

} // namespace telar::examples
