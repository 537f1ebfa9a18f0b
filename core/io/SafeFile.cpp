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

/// Opens `path` for reading without blocking and checks that it is a regular file.
/// Returns the descriptor (blocking again), or why not (Io when the reason is the OS's).
Result<int> openRegular(const QString& path, struct stat* st) {
    const QByteArray native = QFile::encodeName(path);
    const int fd = ::open(native.constData(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        const int e = errno;
        if (e == EISDIR)
            return Failure{tr("is a folder, not a file")};
        // A path that names nothing is bad input, like a wrong option; the rest is the OS's.
        Failure f{tr("cannot open: %1").arg(osReason(e))};
        if (e != ENOENT && e != ENOTDIR)
            f.kind = Failure::Kind::Io;
        return f;
    }
    if (::fstat(fd, st) != 0) {
        const int e = errno;
        ::close(fd);
        return Failure::io(tr("cannot read: %1").arg(osReason(e)));
    }
    if (!S_ISREG(st->st_mode)) {
        ::close(fd);
        return Failure{S_ISDIR(st->st_mode)
                           ? tr("is a folder, not a file")
                           : tr("not a regular file (%1); only regular files are read")
                                 .arg(kindName(unsigned(st->st_mode)))};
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

Result<std::unique_ptr<QFile>> openForReading(const QString& path) {
    struct stat st {};
    const Result<int> fd = openRegular(path, &st);
    if (!fd)
        return fd.failure().at(path);
    auto f = std::make_unique<QFile>();
    // Unbuffered: callers read in large pieces; QFile's buffer would only copy.
    if (!f->open(*fd, QIODevice::ReadOnly | QIODevice::Unbuffered, QFileDevice::AutoCloseHandle)) {
        ::close(*fd);
        return Failure::io(tr("cannot open: %1").arg(f->errorString())).at(path);
    }
    return f;
}

Result<QByteArray> readAll(const QString& path, qint64 limit) {
    struct stat st {};
    const Result<int> opened = openRegular(path, &st);
    if (!opened)
        return opened.failure().at(path);
    const int fd = *opened;
    auto tooLarge = [&](qint64 n, bool atLeast) {
        ::close(fd);
        return Failure{tr("%1: file too large (%2%3 bytes; at most %4 are read)")
                           .arg(path, atLeast ? tr("more than ") : QString())
                           .arg(atLeast ? limit : n)
                           .arg(limit)};
    };
    if (qint64(st.st_size) > limit)
        return tooLarge(qint64(st.st_size), false);
    // The size is only a hint (the file may grow while it is read): read at most limit + 1.
    QByteArray out;
    out.reserve(qsizetype(st.st_size));
    char buf[1 << 16];
    while (out.size() <= limit) {
        const qint64 want = std::min<qint64>(qint64(sizeof buf), limit + 1 - out.size());
        const ssize_t n = ::read(fd, buf, size_t(want));
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            const int e = errno;
            ::close(fd);
            return Failure::io(tr("%1: cannot read: %2").arg(path, osReason(e)));
        }
        if (n == 0)
            break;
        out.append(buf, qsizetype(n));
    }
    if (out.size() > limit)
        return tooLarge(limit + 1, true);
    ::close(fd);
    return out;
}

Status checkDestination(const QString& path) {
    if (path.isEmpty())
        return Failure{tr("no file name given")};
    const QByteArray native = QFile::encodeName(path);
    struct stat st {};
    if (::stat(native.constData(), &st) == 0) {
        if (S_ISDIR(st.st_mode))
            return Failure{tr("%1: is a folder; give a file name").arg(path)};
        if (!S_ISREG(st.st_mode))
            return Failure{tr("%1: is %2, not a regular file; give another file name")
                               .arg(path, kindName(unsigned(st.st_mode)))};
    }
    const QString dir = QFileInfo(path).absolutePath();
    struct stat ds {};
    if (::stat(QFile::encodeName(dir).constData(), &ds) != 0) {
        const int e = errno;
        Failure f{tr("%1: folder %2 cannot be used: %3").arg(path, dir, osReason(e))};
        if (e != ENOENT && e != ENOTDIR)
            f.kind = Failure::Kind::Io;
        return f;
    }
    if (!S_ISDIR(ds.st_mode))
        return Failure{tr("%1: %2 is not a folder").arg(path, dir)};
    if (::access(QFile::encodeName(dir).constData(), W_OK | X_OK) != 0) {
        const int e = errno;
        return Failure::io(tr("%1: cannot write in folder %2: %3").arg(path, dir, osReason(e)));
    }
    return Status::success();
}

void Temporary::discard() {
    if (file) {
        file->close();
        file.reset();
        ::unlink(QFile::encodeName(path).constData());
    }
    path.clear();
}

Result<Temporary> createTemporary(const QString& path) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        const QString name = path + QLatin1Char('.') + randomSuffix() + QStringLiteral(".part");
        // O_EXCL: never an existing file, nor a symbolic link planted at the name.
        const int fd = ::open(QFile::encodeName(name).constData(),
                              O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0) {
            if (errno == EEXIST)
                continue;
            return Failure::io(tr("%1: cannot write: %2").arg(path, osReason(errno)));
        }
        Temporary t{std::make_unique<QFile>(), name};
        if (!t.file->open(fd, QIODevice::WriteOnly | QIODevice::Unbuffered,
                          QFileDevice::AutoCloseHandle)) {
            const QString why = tr("%1: cannot write: %2").arg(path, t.file->errorString());
            ::close(fd);
            t.discard();
            return Failure::io(why);
        }
        return t;
    }
    return Failure::io(tr("%1: cannot write: no free temporary name").arg(path));
}

Result<QString> createTemporaryFolder(const QString& path) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        const QString name = path + QLatin1Char('.') + randomSuffix() + QStringLiteral(".part");
        if (::mkdir(QFile::encodeName(name).constData(), 0777) == 0)
            return name;
        if (errno != EEXIST)
            return Failure::io(tr("%1: cannot create a folder: %2").arg(name, osReason(errno)));
    }
    return Failure::io(tr("%1: cannot create a folder: no free temporary name").arg(path));
}

Status replace(const QString& from, const QString& to) {
    if (std::rename(QFile::encodeName(from).constData(), QFile::encodeName(to).constData()) != 0)
        return Failure::io(tr("%1: cannot move into place: %2").arg(to, osReason(errno)));
    return Status::success();
}

Status copy(const QString& from, const QString& to) {
    Result<std::unique_ptr<QFile>> opened = openForReading(from);
    if (!opened)
        return opened.failure();
    QFile& in = *opened.value();
    Result<Temporary> created = createTemporary(to);
    if (!created)
        return created.failure();
    Temporary& out = created.value();
    auto fail = [&](const QString& why) {
        out.discard();
        return Failure::io(why);
    };
    QByteArray buf;
    while (true) {
        buf = in.read(1 << 20);
        if (buf.isEmpty()) {
            if (in.error() != QFileDevice::NoError)
                return fail(tr("%1: cannot read: %2").arg(from, in.errorString()));
            break;
        }
        if (!writeAll(*out.file, buf))
            return fail(writeError(*out.file, to));
    }
    out.file->close();
    if (Status moved = replace(out.path, to); !moved) {
        out.discard();
        return moved;
    }
    out.file.reset();
    return Status::success();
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
