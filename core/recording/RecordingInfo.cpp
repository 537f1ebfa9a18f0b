#include "RecordingInfo.h"

#include "RecordingFormat.h"
#include "physics/World.h"

namespace telar {

std::uint64_t RecordingInfo::vertexCount() const {
    std::uint64_t n = 0;
    for (const Cloth& c : cloths)
        n += c.vertexCount;
    return n;
}

std::uint64_t RecordingInfo::frameSize() const {
    return RecordingFormat::kFramePrefixSize + vertexCount() * 12 +
           bodies.size() * RecordingFormat::kBodyFrameSize + RecordingFormat::kFrameSuffixSize;
}

RecordingInfo RecordingInfo::fromWorld(const physics::World& world, const SceneLook& look) {
    RecordingInfo info;
    for (const physics::Cloth& c : world.cloths()) {
        Cloth rc;
        rc.name = QString::fromStdString(c.name);
        rc.width = std::uint32_t(c.width);
        rc.height = std::uint32_t(c.height);
        rc.vertexCount = c.count();
        rc.triangles.reserve(c.triangles.size());
        for (const auto& t : c.triangles)
            rc.triangles.push_back({t[0], t[1], t[2]});
        rc.uvs = c.uvs;
        rc.uvs.resize(rc.vertexCount, {0.f, 0.f});
        info.cloths.push_back(std::move(rc));
    }
    for (const physics::Body& b : world.bodies())
        info.bodies.push_back({QString::fromStdString(b.name)});
    info.look = look;
    return info;
}

} // namespace telar
