#pragma once
#include "SceneDescription.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include "util/Result.h"

namespace telar {

/// The .telar scene file: JSON with "format": "telar-scene", "version" (major.minor),
/// "app" (writing app version), "scene" {id, version, values}, "forces" [{id, version,
/// enabled, values}], "simulation" {integrator, dt, substeps, seed, solverSubsteps,
/// solverIterations, longRange, multilevel, strainLimit, selfCollision, clothCollision,
/// warnStrain, unhealthyStrain}, "camera".
/// Format history: 1.0 first; 1.1 adds the solver knobs to "simulation" (a 1.0 file has
/// none: they take their defaults; a 1.0 reader keeps them as unknown keys); 1.2 pins and
/// drags; 1.3 adds cloth contact (selfCollision, clothCollision) to "simulation": a file
/// older than 1.3 runs without it, whatever the scene's defaults.
namespace SceneFile {

inline constexpr int kFormatMajor = 1;
inline constexpr int kFormatMinor = 3; ///< 2: pins and drags; 3: cloth contact

/// A scene file read and validated.
struct Contents {
    SceneDescription description;
    QStringList warnings; ///< unknown keys etc.
};

/// Parses and validates. `name` is used in messages (usually the file name): a failure reads
/// "flag.telar:12:7: expected ','" or "flag.telar: forces[1].strength: ...".
Result<Contents> parse(const QByteArray& bytes, const QString& name, const PluginRegistry& reg);
/// Reads and parses; an Io failure when the file could not be read for an OS reason (not its
/// content).
Result<Contents> read(const QString& path, const PluginRegistry& reg);

QByteArray serialize(const SceneDescription& d, const PluginRegistry& reg);
/// Atomic (QSaveFile): on failure (Io) the old file is intact and the message says why.
Status write(const QString& path, const SceneDescription& d, const PluginRegistry& reg);

} // namespace SceneFile
} // namespace telar
