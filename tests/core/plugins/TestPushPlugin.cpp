#include "TestPushPlugin.h"

using namespace telar;

ParamSchema TestPushPlugin::schema() const {
    ParamSchema s;
    s.addVec3(QStringLiteral("acceleration"), QStringLiteral("Acceleration"),
              QStringLiteral("Push"), Vec3(0, -9.81, 0), -1e9, 1e9, QStringLiteral("m/s²"), {},
              ApplyMode::Live);
    s.addDouble(QStringLiteral("strength"), QStringLiteral("Strength"), QStringLiteral("Push"), 1.0,
                0.0, 100.0, {}, {}, ApplyMode::Rebuild);
    return s;
}

namespace {
/// A field of the plugin's own (the SDK's ForceField path): f = m a, like a constant force per
/// unit mass; pinned particles (inverse mass 0) get nothing.
class PushField final : public ForceField {
public:
    explicit PushField(const Vec3& a) : a_(a) {}
    void accumulate(const ForceInput& in, Vec3* f) const override {
        for (int i = 0; i < in.count; ++i)
            if (in.invMass[i] > 0.0)
                f[i] += (1.0 / in.invMass[i]) * a_;
    }

private:
    Vec3 a_;
};
} // namespace

bool TestPushPlugin::create(const ParamValues& v, quint64, ForceSink& out) const {
    out.field(new PushField(paramVec3(v, QStringLiteral("acceleration")) *
                            paramDouble(v, QStringLiteral("strength"))));
    return true;
}
