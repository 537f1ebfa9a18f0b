#include "RecordingTestData.h"

#include "recording/RecordingWriter.h"

#include <QBuffer>

#include <cmath>
#include <stdexcept>

namespace telar::test {

namespace {
RecordingInfo::Cloth grid(const QString& name, std::uint32_t w, std::uint32_t h) {
    RecordingInfo::Cloth c;
    c.name = name;
    c.width = w;
    c.height = h;
    c.vertexCount = w * h;
    for (std::uint32_t j = 0; j + 1 < h; ++j)
        for (std::uint32_t i = 0; i + 1 < w; ++i) {
            const std::uint32_t a = j * w + i;
            c.triangles.push_back({a, a + 1, a + w});
            c.triangles.push_back({a + 1, a + w + 1, a + w});
        }
    for (std::uint32_t j = 0; j < h; ++j)
        for (std::uint32_t i = 0; i < w; ++i)
            c.uvs.push_back({float(i) / float(w - 1), float(j) / float(h - 1)});
    return c;
}
} // namespace

RecordingInfo sampleInfo(std::uint32_t framesPerChunk) {
    RecordingInfo info;
    info.appVersion = "0.1.0";
    info.sceneId = "flag";
    info.fps = 30.0;
    info.dt = 1.0 / 600.0;
    info.framesPerChunk = framesPerChunk;
    info.cloths.push_back(grid("flag", 4, 3));
    info.cloths.push_back(grid("small one", 2, 2));
    info.bodies.push_back({"ball"});
    info.look.cloths.resize(2);
    info.look.cloths[0].texture = ":/scenes/flag/spain.png";
    info.look.cloths[1].color = "#ff0000";
    info.look.bodies.resize(1);
    Prop pole;
    pole.a = physics::Vec3(0, 0, 0);
    pole.b = physics::Vec3(0, 2, 0);
    info.look.props.push_back(pole);
    info.sceneDescription = R"({"format": "telar-scene", "scene": {"id": "flag"}})";
    return info;
}

FrameSnapshot sampleFrame(const RecordingInfo& info, std::uint64_t k) {
    FrameSnapshot f;
    f.time = double(k) / info.fps;
    f.step = k * 20;
    f.kineticEnergy = 0.5 * double(k);
    f.maxStrain = 0.01;
    for (std::size_t c = 0; c < info.cloths.size(); ++c) {
        FrameSnapshot::ClothFrame cf;
        for (std::uint32_t v = 0; v < info.cloths[c].vertexCount; ++v) {
            cf.positions.push_back(float(v) * 0.1f + float(c));
            cf.positions.push_back(1.0f - 0.01f * float(k) * float(v + 1));
            cf.positions.push_back(float(std::sin(0.1 * double(k) + double(v))));
        }
        f.cloths.push_back(std::move(cf));
    }
    for (std::size_t b = 0; b < info.bodies.size(); ++b)
        f.bodies.push_back({physics::Vec3(0.0, 1.0 - 0.05 * double(k), 0.5), 0.25});
    return f;
}

QByteArray sampleRecording(std::uint64_t frames, std::uint32_t framesPerChunk) {
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    RecordingWriter w;
    QString error;
    const RecordingInfo info = sampleInfo(framesPerChunk);
    if (!w.open(&buf, info).into(&error))
        throw std::runtime_error(error.toStdString());
    for (std::uint64_t k = 0; k < frames; ++k) {
        if (k == 2)
            (void)w.addAction({double(k) / info.fps, "cut-wind", true}); // open: cannot fail
        if (!w.addFrame(sampleFrame(info, k)).into(&error))
            throw std::runtime_error(error.toStdString());
    }
    if (!w.finish().into(&error))
        throw std::runtime_error(error.toStdString());
    return bytes;
}

} // namespace telar::test
