#pragma once
#include <QUndoCommand>
#include <QVariant>

namespace telar::desktop {

class Document;

/// Sets one value (by path) of the document. Consecutive commands on the same path
/// within one interaction (same merge serial: a slider drag, a spin box being scrolled)
/// merge into one undo step; a merge that lands back on the original value makes the
/// command obsolete, so it disappears from the stack (Tiled's ChangeValue pattern).
class SetValueCommand : public QUndoCommand {
public:
    SetValueCommand(Document* doc, QString path, QVariant before, QVariant after, int serial,
                    const QString& text);
    void undo() override;
    void redo() override;
    int id() const override { return id_; }
    bool mergeWith(const QUndoCommand* other) override;

    const QString& path() const { return path_; }
    /// One id per path, so QUndoStack only offers merges between edits of the same key.
    static int idForPath(const QString& path);

private:
    Document* doc_;
    QString path_;
    QVariant before_, after_;
    int serial_;
    int id_;
};

} // namespace telar::desktop
