#include "SetValueCommand.h"

#include "Document.h"

#include <QHash>

namespace telar::desktop {

int SetValueCommand::idForPath(const QString& path) {
    static QHash<QString, int> ids; // GUI thread only
    auto it = ids.find(path);
    if (it == ids.end())
        it = ids.insert(path, 1000 + int(ids.size()));
    return *it;
}

SetValueCommand::SetValueCommand(Document* doc, QString path, QVariant before, QVariant after,
                                 int serial, const QString& text)
    : QUndoCommand(text), doc_(doc), path_(std::move(path)), before_(std::move(before)),
      after_(std::move(after)), serial_(serial), id_(idForPath(path_)) {
    setObsolete(before_ == after_);
}

void SetValueCommand::undo() {
    doc_->setValue(path_, before_);
}
void SetValueCommand::redo() {
    doc_->setValue(path_, after_);
}

bool SetValueCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetValueCommand*>(other); // same id => same type
    if (o->path_ != path_ || o->serial_ != serial_)
        return false;
    after_ = o->after_;
    setObsolete(before_ == after_);
    return true;
}

} // namespace telar::desktop
