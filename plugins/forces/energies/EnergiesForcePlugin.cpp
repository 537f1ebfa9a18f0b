#include "EnergiesForcePlugin.h"

#include "StudyEnergies.h"

namespace telar {

namespace {

class EnergiesField final : public ForceField {
public:
    explicit EnergiesField(bool damping) : damping_(damping) {}
    void accumulate(const ForceInput& in, Vec3* f) const override {
        energies::addForces(in, f, {}, damping_);
    }

private:
    bool damping_;
};

} // namespace

ParamSchema EnergiesForcePlugin::schema() const {
    ParamSchema s;
    s.addBool(QStringLiteral("damping"), tr("Fabric damping"), tr("Energies"), true,
              tr("Damp the stretch of each neighbour pair by the fabric's damping time × its "
                 "tangent stiffness (the study's energies have no dissipation of their own)."));
    return s;
}

bool EnergiesForcePlugin::create(const ParamValues& values, quint64 /*seed*/,
                                 ForceSink& out) const {
    out.field(new EnergiesField(values.value(QStringLiteral("damping"), true).toBool()));
    return true;
}

} // namespace telar
