#pragma once
#include "scene/SceneDescription.h"

#include <QUndoCommand>

namespace telar::desktop {

class Document;

/// A structural edit (a force added, removed or moved): swaps the whole description, so
/// force indices in paths stay consistent whichever way the stack is walked.
class DescriptionCommand : public QUndoCommand {
public:
    DescriptionCommand(Document* doc, SceneDescription before, SceneDescription after,
                       const QString& text);
    void undo() override;
    void redo() override;

private:
    Document* doc_;
    SceneDescription before_, after_;
};

} // namespace telar::desktop
