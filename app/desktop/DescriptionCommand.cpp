#include "DescriptionCommand.h"

#include "Document.h"

namespace telar::desktop {

DescriptionCommand::DescriptionCommand(Document* doc, SceneDescription before,
                                       SceneDescription after, const QString& text)
    : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)) {}

void DescriptionCommand::undo() {
    doc_->replaceDescription(before_);
}
void DescriptionCommand::redo() {
    doc_->replaceDescription(after_);
}

} // namespace telar::desktop
