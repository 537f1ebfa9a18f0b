#pragma once
// Reading and writing files without trusting what is at the path.
//
// Readers accept regular files only: a FIFO would block forever, a device (/dev/zero)
// has no size and never ends. They open without blocking (O_NONBLOCK, so opening a FIFO
// returns at once), check fstat() on the descriptor they will read (not the path, which
// can change in between) and read at most `limit + 1` bytes, whatever the file claims.
//
// Writers never write through a name they did not create: a temporary is created next to
// the destination under a fresh unique name (O_CREAT | O_EXCL, which also refuses a
// symbolic link planted at that name) and renamed over the destination when complete.
// A temporary left by a killed run keeps its own name and is never reused or truncated.
//
// Every message names the path and, for a failed system call, the OS reason
// ("No space left on device").
#include <QByteArray>
#include <QFile>
#include <QString>

#include "util/Result.h"

#include <memory>
#include <utility>

class QIODevice;

namespace telar::SafeFile {

/// The OS's text for errno value `errnum` ("No space left on device").
QString osReason(int errnum);

/// What kind of file `mode` (st_mode) is, for messages: "a folder", "a FIFO", "a device"...
QString kindName(unsigned mode);

/// Empty if `path` names a regular file (after following symbolic links); else why not,
/// e.g. "not a regular file (a FIFO)" or "cannot open: No such file or directory".
QString whyNotRegular(const QString& path);

/// Opens a regular file for reading; "PATH: why" for anything else, an Io failure when the
/// reason is the OS's (permissions, a read error), not the kind of file or a missing one.
Result<std::unique_ptr<QFile>> openForReading(const QString& path);

/// Reads a whole regular file of at most `limit` bytes (reading no more than limit + 1).
/// A failure names the path and the reason (Io as for openForReading).
Result<QByteArray> readAll(const QString& path, qint64 limit);

/// Success if a file can be written at `path`: its folder exists and is writable and `path`
/// is not a folder or a special file. Else why not, Io when the reason is the OS's (checked
/// before a long run starts).
Status checkDestination(const QString& path);

/// A temporary file being written: `file` is open for unbuffered writing (it was opened
/// from a descriptor, so its fileName() is empty: `path` is its name).
struct Temporary {
    std::unique_ptr<QFile> file;
    QString path;
    explicit operator bool() const { return file != nullptr; }
    /// Closes and unlinks the temporary (only the file this process created).
    void discard();
};

/// A new file `<path>.XXXXXX.part` (unique, created exclusively, mode 0666 & ~umask),
/// open for unbuffered writing. An Io failure when it cannot be created.
Result<Temporary> createTemporary(const QString& path);

/// A new empty folder `<path>.XXXXXX.part` created exclusively (its path); Io failure if not.
Result<QString> createTemporaryFolder(const QString& path);

/// rename(2) `from` over `to`; an Io failure "TO: cannot move into place: reason".
Status replace(const QString& from, const QString& to);

/// Copies `from` (a regular file) to `to` through a temporary, replacing `to` atomically.
/// Io when the OS refused (as openForReading for `from`).
Status copy(const QString& from, const QString& to);

/// Writes all `n` bytes. A short write (the file-size limit or a full disk reached part-way)
/// is followed by a write of the rest, which fails with the OS reason in errorString().
bool writeAll(QIODevice& device, const char* data, qint64 n);
inline bool writeAll(QIODevice& device, const QByteArray& bytes) {
    return writeAll(device, bytes.constData(), bytes.size());
}

/// "PATH: cannot write: REASON" for a QFile whose write failed (the OS reason when there
/// is one, else "short write (disk full or file too large)").
QString writeError(const QFile& f, const QString& path);

} // namespace telar::SafeFile
