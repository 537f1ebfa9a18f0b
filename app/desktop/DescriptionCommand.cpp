#include "DescriptionCommand.h"

#include "Document.h"

namespace telar::desktop {

DescriptionCommand::DescriptionCommand(Document* doc, SceneDescription before,
                                       SceneDescription after, const QString& text,
                                       const QString& mergeKey, int serial)
    : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)),
      mergeKey_(mergeKey), serial_(serial) {}

bool DescriptionCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const DescriptionCommand*>(other);
    if (!o || o->mergeKey_ != mergeKey_ || o->serial_ != serial_ || mergeKey_.isEmpty())
        return false;
    after_ = o->after_;
    return true;
}

void DescriptionCommand::undo() {
    doc_->replaceDescription(before_);
}
void DescriptionCommand::redo() {
    doc_->replaceDescription(after_);
}

} // namespace telar::desktop
