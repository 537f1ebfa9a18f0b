#pragma once
// Shared body of the force plugins below: a valid ForcePlugin whose id() comes from a macro.
#include "physics/StandardForces.h"
#include "plugin/ForcePlugin.h"

#define TELAR_BROKEN_FORCE_BODY(ID)                                                                \
    QString id() const override {                                                                  \
        return QStringLiteral(ID);                                                                 \
    }                                                                                              \
    QString name() const override {                                                                \
        return QStringLiteral(ID);                                                                 \
    }                                                                                              \
    telar::ParamSchema schema() const override {                                                   \
        return {};                                                                                 \
    }
