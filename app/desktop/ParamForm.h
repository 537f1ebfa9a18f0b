#pragma once
#include "params/ParamSchema.h"

#include <QHash>
#include <QWidget>

class QScrollArea;

namespace telar::desktop {

class ParamEditor;

/// A form built from a ParamSchema: one QGroupBox with a QFormLayout per group (in the
/// schema's order), one editor per entry. Paths are prefix + key ("scene.gridWidth").
class ParamForm : public QWidget {
    Q_OBJECT
public:
    ParamForm(const ParamSchema& schema, const QString& prefix, QWidget* parent = nullptr);

    void setValues(const ParamValues& values);
    /// Updates one editor from the model (undo/redo, file load); emits nothing.
    void setValue(const QString& key, const QVariant& v);
    ParamEditor* editor(const QString& key) const { return editors_.value(key); }
    QStringList keys() const { return order_; }
    const QString& prefix() const { return prefix_; }

Q_SIGNALS:
    void edited(const QString& path, const QVariant& value);
    void editFinished(const QString& path);

private:
    QString prefix_;
    QHash<QString, ParamEditor*> editors_;
    QStringList order_;
};

/// Keeps `scroll` at least as wide as its widget's narrowest layout plus a vertical scroll
/// bar: no editor is ever clipped and no horizontal scroll bar appears. Call it again
/// whenever the widget changes (a new form, a language switch).
void fitScrollAreaToWidget(QScrollArea* scroll);

} // namespace telar::desktop
