#pragma once
// Exports of a recording for other tools.
//
// OBJ + PC2 (one pair per cloth): `<out>/<cloth>.obj` holds the mesh at frame 0 (v, vt, and
// faces as v/vt, vertices in the recording's order) and `<out>/<cloth>.pc2` the point cache
// of every frame (the format read by Blender's Mesh Cache modifier, 3ds Max and Maya):
//   char[12] "POINTCACHE2\0", i32 version = 1, i32 points, f32 start frame, f32 sampling,
//   i32 samples, then f32 x,y,z per point per sample; all little-endian.
// Coordinates are Telar's: metres, y up.
//
// Files are written under fresh temporary names (created exclusively, never through a
// planted link) and renamed into place only when every file is complete: a cancelled or
// failed export leaves nothing behind. Names written into the OBJ text are sanitised.
#include <QString>
#include <QStringList>

#include "util/Result.h"

#include <atomic>
#include <cstdint>
#include <functional>

namespace telar {

class RecordingReader;

namespace Exporters {

struct Options {
    /// Called after each frame; return false to cancel. May be empty.
    std::function<bool(std::uint64_t done, std::uint64_t total)> progress;
    /// Set (from another thread or a signal handler) to cancel.
    const std::atomic<bool>* cancel = nullptr;
};

/// What an export that succeeded wrote. A failed export is a Failure: one line, Io when the
/// OS refused (a file could not be written or read), Cancelled (no message) when cancelled.
struct Exported {
    QStringList files; ///< written files
    /// One line each: what the export left out (a cloth's texture that could not be copied
    /// beside the OBJ: its material has the colour only). Shown to the user.
    QStringList warnings;
};

/// File name (without extension) for cloth `index` named `name`: safe characters only,
/// "cloth<index>" when empty, unique among `taken`.
QString clothFileName(const QString& name, int index, QStringList* taken);

Result<Exported> exportObjPc2(const RecordingReader& rec, const QString& outDir,
                              const Options& opts = {});

} // namespace Exporters
} // namespace telar
