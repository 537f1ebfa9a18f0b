#include "ParamEditor.h"

#include "BoolEditor.h"
#include "ColorEditor.h"
#include "DoubleEditor.h"
#include "EnumEditor.h"
#include "FileEditor.h"
#include "IntEditor.h"
#include "StringEditor.h"
#include "Vec3Editor.h"

namespace telar::desktop {

ParamEditor::ParamEditor(const ParamSpec& spec, QWidget* parent) : QWidget(parent), spec_(spec) {
    setObjectName(spec.key);
    setToolTip(tooltipFor(spec));
}

ParamEditor* ParamEditor::create(const ParamSpec& spec, QWidget* parent) {
    switch (spec.type) {
    case ParamType::Double:
        return new DoubleEditor(spec, parent);
    case ParamType::Int:
        return new IntEditor(spec, parent);
    case ParamType::Bool:
        return new BoolEditor(spec, parent);
    case ParamType::Enum:
        return new EnumEditor(spec, parent);
    case ParamType::Vec3:
        return new Vec3Editor(spec, parent);
    case ParamType::Color:
        return new ColorEditor(spec, parent);
    case ParamType::String:
        return new StringEditor(spec, parent);
    case ParamType::File:
        return new FileEditor(spec, parent);
    }
    return new StringEditor(spec, parent);
}

QString ParamEditor::tooltipFor(const ParamSpec& spec) {
    QStringList lines;
    if (!spec.tooltip.isEmpty())
        lines << spec.tooltip;
    const bool numeric = spec.type == ParamType::Double || spec.type == ParamType::Int ||
                         spec.type == ParamType::Vec3;
    if (numeric && spec.hasRange()) {
        const QString unit = spec.unit.isEmpty() ? QString() : QLatin1Char(' ') + spec.unit;
        lines << tr("Range: %1 to %2%3")
                     .arg(QString::number(spec.minimum), QString::number(spec.maximum), unit);
    } else if (!spec.unit.isEmpty()) {
        lines << tr("Unit: %1").arg(spec.unit);
    }
    switch (spec.apply) {
    case ApplyMode::Live:
        lines << tr("Applies to the running simulation at once.");
        break;
    case ApplyMode::Forces:
        lines << tr("Applies at once: the forces are made again, the cloth keeps its motion.");
        break;
    case ApplyMode::Solver:
        lines << tr("Applies at once: the solver is made again, the cloth keeps its motion.");
        break;
    case ApplyMode::Rebuild:
        lines << tr("Changing it restarts the scene.");
        break;
    }
    lines << QStringLiteral("<small><tt>%1</tt></small>").arg(spec.key.toHtmlEscaped());
    return QStringLiteral("<p>") + lines.join(QStringLiteral("<br>")) + QStringLiteral("</p>");
}

} // namespace telar::desktop
