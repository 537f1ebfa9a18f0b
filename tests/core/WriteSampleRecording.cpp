// telar_write_sample_recording OUT.telarrec [FRAMES]: a synthetic recording of two 20x15
// cloths with a travelling wave, for the optional Blender check (tests/blender).
#include "recording/RecordingWriter.h"

#include <QCoreApplication>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace telar;

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: telar_write_sample_recording OUT.telarrec [FRAMES]\n");
        return 2;
    }
    const int frames = argc > 2 ? std::atoi(argv[2]) : 90;
    const std::uint32_t w = 20, h = 15;
    RecordingInfo info;
    info.appVersion = QStringLiteral(TELAR_VERSION_STRING);
    info.sceneId = "sample";
    info.fps = 30;
    info.dt = 1.0 / 600.0;
    RecordingInfo::Cloth c;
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
    c.name = "flag";
    info.cloths.push_back(c);
    c.name = "second cloth";
    info.cloths.push_back(c);
    info.bodies.push_back({"ball"});
    info.sceneDescription = R"({"format": "telar-scene", "scene": {"id": "sample"}})";
    RecordingWriter rw;
    QString error;
    if (!rw.open(QString::fromLocal8Bit(argv[1]), info).into(&error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 2;
    }
    for (int k = 0; k < frames; ++k) {
        FrameSnapshot f;
        f.time = k / info.fps;
        f.step = std::uint64_t(k) * 20;
        for (int ci = 0; ci < 2; ++ci) {
            FrameSnapshot::ClothFrame cf;
            for (std::uint32_t j = 0; j < h; ++j)
                for (std::uint32_t i = 0; i < w; ++i) {
                    cf.positions.push_back(0.05f * float(i) + float(ci));
                    cf.positions.push_back(1.5f - 0.05f * float(j) - 0.001f * float(k * i));
                    cf.positions.push_back(0.1f * std::sin(0.2f * float(k) + 0.5f * float(i)) +
                                           0.01f * float(j));
                }
            f.cloths.push_back(std::move(cf));
        }
        f.bodies.push_back({physics::Vec3(0, 1, 0), 0.2});
        if (k == 10)
            (void)rw.addAction({f.time, "cut-wind", true}); // finish() reports any failure
        (void)rw.addFrame(f);
    }
    if (!rw.finish().into(&error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 2;
    }
    return 0;
}
