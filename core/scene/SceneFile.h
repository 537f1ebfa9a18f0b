#pragma once
#include "SceneDescription.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace telar {

/// The .telar scene file: JSON with "format": "telar-scene", "version" (major.minor),
/// "app" (writing app version), "scene" {id, version, values}, "forces" [{id, version,
/// enabled, values}], "simulation" {integrator, dt, substeps, seed, solverSubsteps,
/// solverIterations, longRange, multilevel, strainLimit}, "camera".
/// Format history: 1.0 first; 1.1 adds the solver knobs to "simulation" (a 1.0 file has
/// none: they take their defaults; a 1.0 reader keeps them as unknown keys).
namespace SceneFile {

inline constexpr int kFormatMajor = 1;
inline constexpr int kFormatMinor = 1;

struct ReadResult {
    bool ok = false;
    SceneDescription description;
    QString error; ///< "flag.telar:12:7: expected ','" or "flag.telar: forces[1].strength: ..."
    QStringList warnings; ///< unknown keys etc.
    bool ioError = false; ///< the file could not be read for an OS reason (not its content)
};

/// Parses and validates. `name` is used in messages (usually the file name).
ReadResult parse(const QByteArray& bytes, const QString& name, const PluginRegistry& reg);
ReadResult read(const QString& path, const PluginRegistry& reg);

QByteArray serialize(const SceneDescription& d, const PluginRegistry& reg);
/// Atomic (QSaveFile): on failure the old file is intact and *error says why.
bool write(const QString& path, const SceneDescription& d, const PluginRegistry& reg,
           QString* error);

} // namespace SceneFile
} // namespace telar
