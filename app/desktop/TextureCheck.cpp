#include "TextureCheck.h"

#include "io/SafeFile.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QImageReader>

namespace telar::desktop {

namespace {
QString tr(const char* text) {
    return QCoreApplication::translate("TextureCheck", text);
}

/// The path QFileInfo and QImageReader understand (":/..." for resources).
QString localPath(const QString& path) {
    if (path.startsWith(QLatin1String("qrc:")))
        return QLatin1Char(':') + QUrl(path).path();
    if (path.startsWith(QLatin1String("file:")))
        return QUrl(path).toLocalFile();
    return path;
}
} // namespace

QUrl textureUrl(const QString& path) {
    if (path.startsWith(QLatin1String(":/")))
        return QUrl(QStringLiteral("qrc") + path);
    if (path.startsWith(QLatin1String("qrc:")) || path.startsWith(QLatin1String("file:")))
        return QUrl(path);
    return QUrl::fromLocalFile(path);
}

QString textureProblem(const QString& path) {
    const QString file = localPath(path);
    const QFileInfo info(file);
    if (!info.exists())
        return tr("texture '%1' does not exist").arg(path);
    // Resources are Qt's own; for a file, a FIFO would block the loader and a device
    // (/dev/zero) never ends: only regular files (after links) are loaded.
    if (!file.startsWith(QLatin1Char(':')))
        if (const QString why = SafeFile::whyNotRegular(file); !why.isEmpty())
            return tr("texture '%1': %2").arg(path, why);
    if (!info.isFile())
        return tr("texture '%1' is not a regular file").arg(path);
    if (!info.isReadable())
        return tr("texture '%1' cannot be read (permissions)").arg(path);
    if (info.size() > kMaxTextureBytes)
        return tr("texture '%1' is too large (%2 MB; at most %3 MB)")
            .arg(path)
            .arg(info.size() / (1024 * 1024))
            .arg(kMaxTextureBytes / (1024 * 1024));
    QImageReader reader(file);
    if (!reader.canRead())
        return tr("texture '%1' is not an image Qt can read (%2)").arg(path, reader.errorString());
    const QSize size = reader.size();
    if (size.isValid() && (size.width() > kMaxTextureSide || size.height() > kMaxTextureSide))
        return tr("texture '%1' is %2×%3 pixels; at most %4 a side")
            .arg(path)
            .arg(size.width())
            .arg(size.height())
            .arg(kMaxTextureSide);
    if (size.isValid() && (size.width() <= 0 || size.height() <= 0))
        return tr("texture '%1' has no pixels").arg(path);
    return QString();
}

} // namespace telar::desktop
