#include "SceneDescription.h"

namespace telar {

bool SceneDescription::operator==(const SceneDescription& o) const {
    auto camEq = [](const CameraSpec& a, const CameraSpec& b) {
        return a.position == b.position && a.target == b.target && a.fovDegrees == b.fovDegrees;
    };
    return sceneId == o.sceneId && sceneVersion == o.sceneVersion && values == o.values &&
           forces == o.forces && simulation == o.simulation && hasCamera == o.hasCamera &&
           (!hasCamera || camEq(camera, o.camera)) && unknown == o.unknown;
}

} // namespace telar
