#pragma once
#include <QString>
#include <QUrl>

namespace telar::desktop {

/// Whether an image file can be used as a texture: it exists, is a regular, readable file
/// of at most kMaxTextureBytes, and Qt can decode it as an image of at most
/// kMaxTextureSide pixels a side. Empty when it can; otherwise one translated line naming
/// the file and what is wrong. Every texture the app draws passes through here first, so
/// a bad one is reported and the surface drawn in its plain colour (Qt 3D would draw
/// nothing and log "Unable to find suitable Texture Unit" on every frame).
///
/// `path`: a file path, a Qt resource path (":/...") or a "qrc:" / "file:" URL.
QString textureProblem(const QString& path);

constexpr qint64 kMaxTextureBytes = 64ll * 1024 * 1024;
constexpr int kMaxTextureSide = 16384;

/// "qrc:/..." for a Qt resource path (":/..."), a file URL for a path.
QUrl textureUrl(const QString& path);

} // namespace telar::desktop
