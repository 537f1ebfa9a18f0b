#pragma once
#include "scene/SceneDescription.h"

#include <QUndoCommand>

namespace telar::desktop {

class Document;

/// A structural edit (a force added, removed or moved): swaps the whole description, so
/// force indices in paths stay consistent whichever way the stack is walked.
class DescriptionCommand : public QUndoCommand {
public:
    /// mergeKey: consecutive commands with the same non-empty key and serial merge into
    /// one undo step (a spin box's arrows held on one field of an object).
    DescriptionCommand(Document* doc, SceneDescription before, SceneDescription after,
                       const QString& text, const QString& mergeKey = {}, int serial = 0);
    void undo() override;
    void redo() override;
    int id() const override { return mergeKey_.isEmpty() ? -1 : 0x7e1a; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* doc_;
    SceneDescription before_, after_;
    QString mergeKey_;
    int serial_ = 0;
};

} // namespace telar::desktop
