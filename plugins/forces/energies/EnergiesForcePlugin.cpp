#include "EnergiesForcePlugin.h"

#include "StudyEnergies.h"

#include <memory>

namespace telar {

namespace {

/// Keeps the elements of the cloths it last saw: a world's cloths do not change between
/// evaluations, so they are built once (again only when the input's cloths differ).
class EnergiesField final : public ForceField {
public:
    explicit EnergiesField(bool damping) : damping_(damping) {}
    void accumulate(const ForceInput& in, Vec3* f) const override {
        if (!elements_ || !elements_->matches(in))
            elements_ = std::make_unique<energies::Elements>(in);
        elements_->addForces(in.x, in.v, f, {}, damping_);
    }

private:
    bool damping_;
    mutable std::unique_ptr<energies::Elements> elements_;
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
