#include "SafeFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace telar::SafeFile {
namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("SafeFile", s);
}

void setIo(bool* ioError, bool v) {
    if (ioError)
        *ioError = v;
}

/// Opens `path` for reading without blocking and checks that it is a regular file.
/// Returns the descriptor (blocking again) or -1 with *why.
int openRegular(const QString& path, QString* why, bool* ioError, struct stat* st) {
    const QByteArray native = QFile::encodeName(path);
    const int fd = ::open(native.constData(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        const int e = errno;
        *why = tr("cannot open: %1").arg(osReason(e));
        // A path that names nothing is bad input, like a wrong option; the rest is the OS's.
        setIo(ioError, e != EISDIR && e != ENOENT && e != ENOTDIR);
        if (e == EISDIR)
            *why = tr("is a folder, not a file");
        return -1;
    }
    if (::fstat(fd, st) != 0) {
        const int e = errno;
        ::close(fd);
        *why = tr("cannot read: %1").arg(osReason(e));
        setIo(ioError, true);
        return -1;
    }
    if (!S_ISREG(st->st_mode)) {
        ::close(fd);
        *why = S_ISDIR(st->st_mode) ? tr("is a folder, not a file")
                                    : tr("not a regular file (%1); only regular files are read")
                                          .arg(kindName(unsigned(st->st_mode)));
        setIo(ioError, false);
        return -1;
    }
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0)
        ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    return fd;
}

QString randomSuffix() {
    static const char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    QString s;
    for (int i = 0; i < 6; ++i)
        s += QLatin1Char(kChars[QRandomGenerator::global()->bounded(int(sizeof kChars) - 1)]);
    return s;
}

} // namespace

QString osReason(int errnum) {
    return QString::fromLocal8Bit(std::strerror(errnum));
}

QString kindName(unsigned mode) {
    if (S_ISDIR(mode))
        return tr("a folder");
    if (S_ISFIFO(mode))
        return tr("a FIFO");
    if (S_ISCHR(mode))
        return tr("a character device");
    if (S_ISBLK(mode))
        return tr("a block device");
    if (S_ISSOCK(mode))
        return tr("a socket");
    if (S_ISLNK(mode))
        return tr("a symbolic link");
    return tr("a regular file");
}

QString whyNotRegular(const QString& path) {
    struct stat st {};
    if (::stat(QFile::encodeName(path).constData(), &st) != 0)
        return tr("cannot open: %1").arg(osReason(errno));
    if (S_ISREG(st.st_mode))
        return {};
    if (S_ISDIR(st.st_mode))
        return tr("is a folder, not a file");
    return tr("not a regular file (%1); only regular files are read")
        .arg(kindName(unsigned(st.st_mode)));
}

std::unique_ptr<QFile> openForReading(const QString& path, QString* error, bool* ioError) {
    QString why;
    struct stat st {};
    setIo(ioError, false);
    const int fd = openRegular(path, &why, ioError, &st);
    if (fd < 0) {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return nullptr;
    }
    auto f = std::make_unique<QFile>();
    // Unbuffered: callers read in large pieces; QFile's buffer would only copy.
    if (!f->open(fd, QIODevice::ReadOnly | QIODevice::Unbuffered, QFileDevice::AutoCloseHandle)) {
        ::close(fd);
        *error = QStringLiteral("%1: %2").arg(path, tr("cannot open: %1").arg(f->errorString()));
        setIo(ioError, true);
        return nullptr;
    }
    return f;
}

bool readAll(const QString& path, qint64 limit, QByteArray* out, QString* error, bool* ioError) {
    QString why;
    struct stat st {};
    setIo(ioError, false);
    const int fd = openRegular(path, &why, ioError, &st);
    if (fd < 0) {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
    auto tooLarge = [&](qint64 n, bool atLeast) {
        ::close(fd);
        *error = tr("%1: file too large (%2%3 bytes; at most %4 are read)")
                     .arg(path, atLeast ? tr("more than ") : QString())
                     .arg(atLeast ? limit : n)
                     .arg(limit);
        setIo(ioError, false);
        return false;
    };
    if (qint64(st.st_size) > limit)
        return tooLarge(qint64(st.st_size), false);
    // The size is only a hint (the file may grow while it is read): read at most limit + 1.
    out->clear();
    out->reserve(qsizetype(st.st_size));
    char buf[1 << 16];
    while (out->size() <= limit) {
        const qint64 want = std::min<qint64>(qint64(sizeof buf), limit + 1 - out->size());
        const ssize_t n = ::read(fd, buf, size_t(want));
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            const int e = errno;
            ::close(fd);
            *error = tr("%1: cannot read: %2").arg(path, osReason(e));
            setIo(ioError, true);
            return false;
        }
        if (n == 0)
            break;
        out->append(buf, qsizetype(n));
    }
    if (out->size() > limit) {
        out->clear();
        return tooLarge(limit + 1, true);
    }
    ::close(fd);
    return true;
}

QString checkDestination(const QString& path, bool* ioError) {
    setIo(ioError, false);
    if (path.isEmpty())
        return tr("no file name given");
    const QByteArray native = QFile::encodeName(path);
    struct stat st {};
    if (::stat(native.constData(), &st) == 0) {
        if (S_ISDIR(st.st_mode))
            return tr("%1: is a folder; give a file name").arg(path);
        if (!S_ISREG(st.st_mode))
            return tr("%1: is %2, not a regular file; give another file name")
                .arg(path, kindName(unsigned(st.st_mode)));
    }
    const QString dir = QFileInfo(path).absolutePath();
    struct stat ds {};
    if (::stat(QFile::encodeName(dir).constData(), &ds) != 0) {
        const int e = errno;
        setIo(ioError, e != ENOENT && e != ENOTDIR);
        return tr("%1: folder %2 cannot be used: %3").arg(path, dir, osReason(e));
    }
    if (!S_ISDIR(ds.st_mode))
        return tr("%1: %2 is not a folder").arg(path, dir);
    if (::access(QFile::encodeName(dir).constData(), W_OK | X_OK) != 0) {
        const int e = errno;
        setIo(ioError, true);
        return tr("%1: cannot write in folder %2: %3").arg(path, dir, osReason(e));
    }
    return {};
}

void Temporary::discard() {
    if (file) {
        file->close();
        file.reset();
        ::unlink(QFile::encodeName(path).constData());
    }
    path.clear();
}

Temporary createTemporary(const QString& path, QString* error) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        const QString name = path + QLatin1Char('.') + randomSuffix() + QStringLiteral(".part");
        // O_EXCL: never an existing file, nor a symbolic link planted at the name.
        const int fd = ::open(QFile::encodeName(name).constData(),
                              O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0) {
            if (errno == EEXIST)
                continue;
            *error = tr("%1: cannot write: %2").arg(path, osReason(errno));
            return {};
        }
        Temporary t{std::make_unique<QFile>(), name};
        if (!t.file->open(fd, QIODevice::WriteOnly | QIODevice::Unbuffered,
                          QFileDevice::AutoCloseHandle)) {
            *error = tr("%1: cannot write: %2").arg(path, t.file->errorString());
            ::close(fd);
            t.discard();
            return {};
        }
        return t;
    }
    *error = tr("%1: cannot write: no free temporary name").arg(path);
    return {};
}

QString createTemporaryFolder(const QString& path, QString* error) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        const QString name = path + QLatin1Char('.') + randomSuffix() + QStringLiteral(".part");
        if (::mkdir(QFile::encodeName(name).constData(), 0777) == 0)
            return name;
        if (errno != EEXIST) {
            *error = tr("%1: cannot create a folder: %2").arg(name, osReason(errno));
            return {};
        }
    }
    *error = tr("%1: cannot create a folder: no free temporary name").arg(path);
    return {};
}

bool replace(const QString& from, const QString& to, QString* error) {
    if (std::rename(QFile::encodeName(from).constData(), QFile::encodeName(to).constData()) != 0) {
        *error = tr("%1: cannot move into place: %2").arg(to, osReason(errno));
        return false;
    }
    return true;
}

bool copy(const QString& from, const QString& to, QString* error, bool* ioError) {
    auto in = openForReading(from, error, ioError);
    if (!in)
        return false;
    setIo(ioError, true);
    Temporary out = createTemporary(to, error);
    if (!out)
        return false;
    auto fail = [&](const QString& why) {
        *error = why;
        out.discard();
        return false;
    };
    QByteArray buf;
    while (true) {
        buf = in->read(1 << 20);
        if (buf.isEmpty()) {
            if (in->error() != QFileDevice::NoError)
                return fail(tr("%1: cannot read: %2").arg(from, in->errorString()));
            break;
        }
        if (!writeAll(*out.file, buf))
            return fail(writeError(*out.file, to));
    }
    out.file->close();
    if (!replace(out.path, to, error)) {
        out.discard();
        return false;
    }
    out.file.reset();
    setIo(ioError, false);
    return true;
}

bool writeAll(QIODevice& device, const char* data, qint64 n) {
    qint64 done = 0;
    while (done < n) {
        const qint64 w = device.write(data + done, n - done);
        if (w <= 0)
            return false;
        done += w;
    }
    return true;
}

QString writeError(const QFile& f, const QString& path) {
    return tr("%1: cannot write: %2")
        .arg(path, f.error() == QFileDevice::NoError
                       ? tr("short write (disk full or file too large)")
                       : f.errorString());
}

} // namespace telar::SafeFile
