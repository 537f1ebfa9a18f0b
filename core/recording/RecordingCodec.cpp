#include "RecordingCodec.h"

#include "Crc32.h"
#include "LittleEndianReader.h"
#include "LittleEndianWriter.h"
#include "RecordingFormat.h"

#include <QCoreApplication>

#include <cmath>
#include <cstring>

namespace telar::RecordingCodec {
namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("RecordingCodec", s);
}

void writeVec(LittleEndianWriter& w, const physics::Vec3& v) {
    w.f64(v.x());
    w.f64(v.y());
    w.f64(v.z());
}
physics::Vec3 readVec(LittleEndianReader& r) {
    const double x = r.f64(), y = r.f64(), z = r.f64();
    return {x, y, z};
}

// Smallest encoded sizes, used to bound counts before allocating.
constexpr std::uint64_t kMinClothBytes = 4 + 4 + 4 + 4 + 4 + 4 + 4 + 1; // empty strings
constexpr std::uint64_t kMinBodyBytes = 4 + 4 + 4;
constexpr std::uint64_t kMinPropBytes = 1 + 48 + 8 + 4 + 4;
constexpr std::uint64_t kMinActionBytes = 8 + 4 + 1;
constexpr std::uint64_t kDragBytes = 8 + 1 + 3 * 4 + 3 * 8;

} // namespace

QByteArray encodeMeta(const RecordingInfo& info) {
    QByteArray b;
    LittleEndianWriter w(&b);
    w.string(info.appVersion);
    w.string(info.sceneId);
    w.f64(info.fps);
    w.f64(info.dt);
    w.u32(info.framesPerChunk);
    return b;
}

Status decodeMeta(const QByteArray& payload, RecordingInfo* info) {
    LittleEndianReader r(payload);
    info->appVersion = r.string();
    info->sceneId = r.string();
    info->fps = r.f64();
    info->dt = r.f64();
    info->framesPerChunk = r.u32();
    if (r.failed())
        return Failure{tr("the META chunk is too short")};
    if (!std::isfinite(info->fps) || info->fps <= 0.0 || info->fps > 1e6)
        return Failure{tr("the frame rate %1 is not a positive number").arg(info->fps)};
    if (!std::isfinite(info->dt) || info->dt < 0.0)
        info->dt = 0.0;
    return Status::success();
}

QByteArray encodeTopology(const RecordingInfo& info) {
    QByteArray b;
    b.reserve(qsizetype(info.vertexCount() * 8 + 1024));
    LittleEndianWriter w(&b);
    w.u32(std::uint32_t(info.cloths.size()));
    for (std::size_t ci = 0; ci < info.cloths.size(); ++ci) {
        const RecordingInfo::Cloth& c = info.cloths[ci];
        const ClothLook look = ci < info.look.cloths.size() ? info.look.cloths[ci] : ClothLook{};
        w.string(c.name);
        w.u32(c.width);
        w.u32(c.height);
        w.u32(c.vertexCount);
        w.u32(std::uint32_t(c.triangles.size()));
        for (const auto& t : c.triangles) {
            w.u32(t[0]);
            w.u32(t[1]);
            w.u32(t[2]);
        }
        for (std::uint32_t v = 0; v < c.vertexCount; ++v) {
            const auto uv = v < c.uvs.size() ? c.uvs[v] : std::array<float, 2>{0.f, 0.f};
            w.f32(uv[0]);
            w.f32(uv[1]);
        }
        w.string(look.texture);
        w.string(look.color);
        w.u8(look.doubleSided ? 1 : 0);
    }
    w.u32(std::uint32_t(info.bodies.size()));
    for (std::size_t bi = 0; bi < info.bodies.size(); ++bi) {
        const BodyLook look = bi < info.look.bodies.size() ? info.look.bodies[bi] : BodyLook{};
        w.string(info.bodies[bi].name);
        w.string(look.color);
        w.string(look.texture);
    }
    w.u32(std::uint32_t(info.look.props.size()));
    for (const Prop& p : info.look.props) {
        w.u8(std::uint8_t(p.kind));
        writeVec(w, p.a);
        writeVec(w, p.b);
        w.f64(p.radius);
        w.string(p.color);
        w.string(p.texture);
    }
    w.string(info.look.skyTop);
    w.string(info.look.skyBottom);
    writeVec(w, info.look.camera.position);
    writeVec(w, info.look.camera.target);
    w.f64(info.look.camera.fovDegrees);
    return b;
}

Status decodeTopology(const QByteArray& payload, RecordingInfo* info) {
    LittleEndianReader r(payload);
    info->cloths.clear();
    info->bodies.clear();
    info->look = SceneLook{};
    // A count read past the end is 0: say that the chunk ended, not that 0 is too many.
    auto endedEarly = [&](const QString& what) {
        return Failure{
            tr("the topology chunk (%1 bytes) ends before %2").arg(payload.size()).arg(what)};
    };
    const std::uint32_t clothCount = r.u32();
    if (r.failed())
        return endedEarly(tr("its cloth count"));
    if (!r.canHold(clothCount, kMinClothBytes))
        return Failure{tr("the topology announces %1 cloths, more than its %2 bytes can hold")
                           .arg(clothCount)
                           .arg(payload.size())};
    info->cloths.resize(clothCount);
    info->look.cloths.resize(clothCount);
    for (std::uint32_t ci = 0; ci < clothCount; ++ci) {
        RecordingInfo::Cloth& c = info->cloths[ci];
        c.name = r.string();
        c.width = r.u32();
        c.height = r.u32();
        c.vertexCount = r.u32();
        const std::uint32_t triCount = r.u32();
        if (r.failed())
            return endedEarly(tr("the triangle count of cloth %1").arg(ci));
        if (c.vertexCount == 0) // a writer never makes one: ClothBuilder needs 2 × 2
            return Failure{tr("cloth %1 has no vertices").arg(ci)};
        if (!r.canHold(triCount, 12))
            return Failure{tr("cloth %1: %2 triangles do not fit in the topology chunk")
                               .arg(ci)
                               .arg(triCount)};
        c.triangles.resize(triCount);
        for (auto& t : c.triangles) {
            t = {r.u32(), r.u32(), r.u32()};
            if (t[0] >= c.vertexCount || t[1] >= c.vertexCount || t[2] >= c.vertexCount)
                return Failure{tr("cloth %1: a triangle refers to a vertex past its %2 vertices")
                                   .arg(ci)
                                   .arg(c.vertexCount)};
        }
        if (!r.canHold(c.vertexCount, 8))
            return Failure{
                tr("cloth %1: %2 UVs do not fit in the topology chunk").arg(ci).arg(c.vertexCount)};
        c.uvs.resize(c.vertexCount);
        for (auto& uv : c.uvs)
            uv = {r.f32(), r.f32()};
        ClothLook& look = info->look.cloths[ci];
        look.texture = r.string();
        look.color = r.string();
        look.doubleSided = r.u8() != 0;
    }
    const std::uint32_t bodyCount = r.u32();
    if (r.failed())
        return endedEarly(tr("its body count"));
    if (!r.canHold(bodyCount, kMinBodyBytes))
        return Failure{
            tr("the topology announces %1 bodies, more than it can hold").arg(bodyCount)};
    info->bodies.resize(bodyCount);
    info->look.bodies.resize(bodyCount);
    for (std::uint32_t bi = 0; bi < bodyCount; ++bi) {
        info->bodies[bi].name = r.string();
        info->look.bodies[bi].color = r.string();
        info->look.bodies[bi].texture = r.string();
    }
    const std::uint32_t propCount = r.u32();
    if (r.failed())
        return endedEarly(tr("its prop count"));
    if (!r.canHold(propCount, kMinPropBytes))
        return Failure{tr("the topology announces %1 props, more than it can hold").arg(propCount)};
    info->look.props.resize(propCount);
    for (Prop& p : info->look.props) {
        const std::uint8_t kind = r.u8();
        p.kind = kind <= std::uint8_t(Prop::Kind::Plane) ? Prop::Kind(kind) : Prop::Kind::Box;
        p.a = readVec(r);
        p.b = readVec(r);
        p.radius = r.f64();
        p.color = r.string();
        p.texture = r.string();
    }
    info->look.skyTop = r.string();
    info->look.skyBottom = r.string();
    info->look.camera.position = readVec(r);
    info->look.camera.target = readVec(r);
    info->look.camera.fovDegrees = r.f64();
    if (r.failed())
        return Failure{tr("the topology chunk ends early")};
    // A frame must fit in a u32-length chunk.
    if (info->frameSize() > 0xFFFFFFFFull)
        return Failure{
            tr("one frame would take %1 bytes, more than a chunk can hold").arg(info->frameSize())};
    return Status::success();
}

QByteArray encodeActions(const std::vector<RecordedAction>& actions) {
    QByteArray b;
    LittleEndianWriter w(&b);
    for (const RecordedAction& a : actions) {
        w.f64(a.time);
        w.string(a.id);
        w.u8(a.on ? 1 : 0);
    }
    return b;
}

Status decodeActions(const QByteArray& payload, std::uint32_t count,
                     std::vector<RecordedAction>* out) {
    LittleEndianReader r(payload);
    if (!r.canHold(count, kMinActionBytes))
        return Failure{tr("%1 actions do not fit in their chunk").arg(count)};
    for (std::uint32_t i = 0; i < count; ++i) {
        RecordedAction a;
        a.time = r.f64();
        a.id = r.string();
        a.on = r.u8() != 0;
        if (r.failed())
            return Failure{tr("the actions chunk ends early")};
        out->push_back(std::move(a));
    }
    return Status::success();
}

QByteArray encodeDrags(const std::vector<RecordedDrag>& drags) {
    QByteArray b;
    LittleEndianWriter w(&b);
    for (const RecordedDrag& e : drags) {
        w.f64(e.time);
        w.u8(static_cast<std::uint8_t>(e.kind));
        w.u32(static_cast<std::uint32_t>(e.cloth));
        w.u32(static_cast<std::uint32_t>(e.column));
        w.u32(static_cast<std::uint32_t>(e.row));
        for (int k = 0; k < 3; ++k)
            w.f64(e.target[k]);
    }
    return b;
}

Status decodeDrags(const QByteArray& payload, std::uint32_t count, std::vector<RecordedDrag>* out) {
    LittleEndianReader r(payload);
    if (!r.canHold(count, kDragBytes))
        return Failure{tr("%1 drag events do not fit in their chunk").arg(count)};
    for (std::uint32_t i = 0; i < count; ++i) {
        RecordedDrag e;
        e.time = r.f64();
        const std::uint8_t kind = r.u8();
        const std::uint32_t cloth = r.u32(), column = r.u32(), row = r.u32();
        for (int k = 0; k < 3; ++k)
            e.target[k] = r.f64();
        if (r.failed())
            return Failure{tr("the drag chunk ends early")};
        if (kind > 2)
            return Failure{tr("drag event %1 has an unknown kind %2").arg(i).arg(kind)};
        if (cloth > 1u << 30 || column > 1u << 30 || row > 1u << 30)
            return Failure{tr("drag event %1 names particle (%2, %3) of cloth %4, past any grid")
                               .arg(i)
                               .arg(column)
                               .arg(row)
                               .arg(cloth)};
        if (!std::isfinite(e.time) || e.time < 0.0 || !e.target.allFinite())
            return Failure{
                tr("drag event %1 has a time or target that is not a finite number").arg(i)};
        e.kind = static_cast<DragEvent::Kind>(kind);
        e.cloth = static_cast<int>(cloth);
        e.column = static_cast<int>(column);
        e.row = static_cast<int>(row);
        out->push_back(e);
    }
    return Status::success();
}

QString checkFrame(const RecordingInfo& info, const FrameSnapshot& f) {
    if (f.cloths.size() != info.cloths.size())
        return tr("the frame has %1 cloths, the recording %2")
            .arg(f.cloths.size())
            .arg(info.cloths.size());
    for (std::size_t i = 0; i < f.cloths.size(); ++i)
        if (f.cloths[i].positions.size() != std::size_t(info.cloths[i].vertexCount) * 3)
            return tr("cloth %1 has %2 coordinates in the frame, %3 expected")
                .arg(i)
                .arg(f.cloths[i].positions.size())
                .arg(std::size_t(info.cloths[i].vertexCount) * 3);
    if (f.bodies.size() != info.bodies.size())
        return tr("the frame has %1 bodies, the recording %2")
            .arg(f.bodies.size())
            .arg(info.bodies.size());
    return {};
}

void encodeFrame(const RecordingInfo& info, const FrameSnapshot& f, QByteArray* out) {
    const qsizetype start = out->size();
    out->reserve(start + qsizetype(info.frameSize()));
    LittleEndianWriter w(out);
    w.f64(f.time);
    w.u64(f.step);
    w.f32(float(f.kineticEnergy));
    w.f32(float(f.maxStrain));
    for (const FrameSnapshot::ClothFrame& c : f.cloths) {
        if constexpr (Q_BYTE_ORDER == Q_LITTLE_ENDIAN) {
            w.bytes(reinterpret_cast<const char*>(c.positions.data()),
                    qsizetype(c.positions.size() * sizeof(float)));
        } else {
            for (float x : c.positions)
                w.f32(x);
        }
    }
    for (const FrameSnapshot::BodyFrame& b : f.bodies) {
        w.f32(float(b.position.x()));
        w.f32(float(b.position.y()));
        w.f32(float(b.position.z()));
        w.f32(float(b.radius));
    }
    w.u32(Crc32::of(out->constData() + start, std::size_t(out->size() - start)));
}

bool frameIntact(const RecordingInfo& info, const char* p) {
    const std::size_t n = std::size_t(info.frameSize() - RecordingFormat::kFrameSuffixSize);
    LittleEndianReader r(p + n, 4);
    return Crc32::of(p, n) == r.u32();
}

void decodeFrame(const RecordingInfo& info, const char* p, FrameSnapshot* f, bool normals) {
    LittleEndianReader r(p, qsizetype(info.frameSize()));
    f->time = r.f64();
    f->step = r.u64();
    f->kineticEnergy = r.f32();
    f->maxStrain = r.f32();
    f->healthy = true;
    f->issue.clear();
    f->cloths.resize(info.cloths.size());
    for (std::size_t ci = 0; ci < info.cloths.size(); ++ci) {
        auto& pos = f->cloths[ci].positions;
        pos.resize(std::size_t(info.cloths[ci].vertexCount) * 3);
        if constexpr (Q_BYTE_ORDER == Q_LITTLE_ENDIAN) {
            if (!pos.empty()) // memcpy may not be given the null data() of an empty vector
                std::memcpy(pos.data(), r.current(), pos.size() * sizeof(float));
            r.skip(pos.size() * sizeof(float));
        } else {
            for (float& x : pos)
                x = r.f32();
        }
        if (normals)
            computeNormals(info.cloths[ci], pos, &f->cloths[ci].normals);
        else
            f->cloths[ci].normals.clear();
    }
    f->bodies.resize(info.bodies.size());
    for (FrameSnapshot::BodyFrame& b : f->bodies) {
        const double x = r.f32(), y = r.f32(), z = r.f32();
        b.position = physics::Vec3(x, y, z);
        b.radius = r.f32();
    }
}

void computeNormals(const RecordingInfo::Cloth& c, const std::vector<float>& positions,
                    std::vector<float>* normals) {
    normals->assign(positions.size(), 0.f);
    auto at = [&](std::uint32_t i) {
        return physics::Vec3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    };
    for (const auto& t : c.triangles) {
        // The cross product's length is twice the area: larger faces weigh more.
        const physics::Vec3 n = (at(t[1]) - at(t[0])).cross(at(t[2]) - at(t[0]));
        for (std::uint32_t v : t)
            for (int k = 0; k < 3; ++k)
                (*normals)[3 * v + k] += float(n[k]);
    }
    for (std::size_t v = 0; v + 2 < normals->size(); v += 3) {
        float* n = normals->data() + v;
        const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len > 0.f && std::isfinite(len)) {
            n[0] /= len;
            n[1] /= len;
            n[2] /= len;
        } else {
            n[0] = 0.f;
            n[1] = 1.f;
            n[2] = 0.f;
        }
    }
}

} // namespace telar::RecordingCodec
