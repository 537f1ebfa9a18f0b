#pragma once
#include "PluginIds.h"
#include "params/ParamSchema.h"
#include "physics/Force.h"

#include <QObject>
#include <QtPlugin>

#include <memory>

namespace telar {

/// A force type: its schema and a factory for physics forces.
class ForcePlugin {
public:
    virtual ~ForcePlugin() = default;
    virtual QString id() const = 0;
    virtual QString name() const = 0;
    virtual QString description() const { return {}; }
    virtual ParamSchema schema() const = 0;
    /// values are validated and complete; seed is the simulation seed mixed with the
    /// force's index, for forces with randomness (the same seed gives the same gusts).
    virtual std::unique_ptr<physics::Force> create(const ParamValues& values,
                                                   quint64 seed) const = 0;
};

} // namespace telar

Q_DECLARE_INTERFACE(telar::ForcePlugin, TELAR_FORCE_PLUGIN_IID)
