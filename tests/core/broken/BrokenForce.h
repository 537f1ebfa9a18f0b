#pragma once
// Shared body of the force plugins below: a valid ForcePlugin (gravity through the SDK).
#include "sdk/ForcePlugin.h"

#define TELAR_BROKEN_FORCE_BODY                                                                    \
    telar::ParamSchema schema() const override {                                                   \
        return {};                                                                                 \
    }
