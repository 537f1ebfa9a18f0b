#pragma once
#include "scene/SceneDescription.h"

#include <QHash>
#include <QObject>
#include <QUndoStack>

namespace telar {
class PluginRegistry;
}

namespace telar::desktop {

/// The open scene: its SceneDescription, file path, dirty state and undo stack.
///
/// Values are addressed by path, the same paths the Runner understands:
/// "scene.<key>", "force.<index>.<key>", "force.<index>.enabled", "simulation.<key>".
/// setValue()/replaceDescription() change the model directly and emit the change (they
/// are what undo commands call); editValue() and the force edits push undo commands.
class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(const PluginRegistry& registry, QObject* parent = nullptr);

    const SceneDescription& description() const { return desc_; }
    const PluginRegistry& registry() const { return registry_; }
    QString filePath() const { return path_; }
    /// The file name, or "Untitled <scene>" before the first save.
    QString displayName() const;
    QUndoStack* undoStack() { return &undo_; }
    bool isModified() const { return !undo_.isClean(); }
    bool isEmpty() const { return desc_.sceneId.isEmpty(); }

    // --- whole documents (each clears the undo history) -----------------------------
    bool newScene(const QString& sceneId, QString* error);
    bool open(const QString& path, QString* error, QStringList* warnings = nullptr);
    /// Writes atomically; on success the document becomes clean and takes the path.
    bool save(const QString& path, QString* error);
    bool revert(QString* error);
    /// Starts a new, unsaved document from a description (command line, --set).
    void startNew(const SceneDescription& d) { adopt(d, QString()); }

    // --- values -----------------------------------------------------------------------
    QVariant value(const QString& path) const;
    /// The schema entry behind a path (nullptr for "force.<i>.enabled" or an unknown path).
    const ParamSpec* spec(const QString& path) const;
    /// The schema of force plugin `id` (empty if not loaded).
    ParamSchema forceSchema(const QString& id) const;
    ParamSchema sceneSchema() const;
    /// Forgets the cached schemas, whose labels are translated when built (language switch).
    void clearSchemaCache() { schemaCache_.clear(); }
    /// Sets without an undo command; emits valueChanged if it changed.
    bool setValue(const QString& path, const QVariant& v, QString* error = nullptr);
    /// Replaces forces/values wholesale (undo of structural edits); emits structureChanged.
    void replaceDescription(const SceneDescription& d);

    // --- undoable edits ---------------------------------------------------------------
    /// Pushes a SetValueCommand. Consecutive edits of one path merge into one undo step
    /// until endEdit() (a slider released, a spin box left).
    void editValue(const QString& path, const QVariant& v);
    void endEdit() { ++mergeSerial_; }
    void addForce(const QString& forceId);
    void removeForce(int index);
    void moveForce(int from, int to);
    void setForceEnabled(int index, bool enabled);
    /// Stores a camera in the scene (saved with it); undoable.
    void setCamera(const CameraSpec& c);
    /// Pins (pinned) or unpins particle (column, row) of cloth `cloth`, in the description's
    /// `pins`; undoable. Undoing an earlier edit of the same particle removes it (the scene's
    /// own state comes back) rather than adding the opposite one.
    void setPin(int cloth, int column, int row, bool pinned);
    /// Objects added to the scene (SceneDescription::objects); each an undoable step.
    void addObject(const SceneObject& o);
    void removeObject(int index);
    /// Replaces object `index`; consecutive edits of one field (`field`) merge into one undo
    /// step until endEdit().
    void setObject(int index, const SceneObject& o, const QString& field);

Q_SIGNALS:
    void valueChanged(const QString& path, const QVariant& value);
    /// Forces added, removed or reordered (or several values changed at once).
    void structureChanged();
    /// New, open, revert: everything changed, forms rebuild and the simulation reloads.
    void descriptionReplaced();
    void filePathChanged(const QString& path);
    void modifiedChanged(bool modified);

private:
    void adopt(const SceneDescription& d, const QString& path);
    void pushDescription(const SceneDescription& after, const QString& text);
    /// editValue() of the scene's fabric keys when it needs more than the one value (a
    /// preset chosen, or a preset's value edited); false when a plain edit does.
    bool editFabric(const QString& path, const QVariant& v);

    const PluginRegistry& registry_;
    SceneDescription desc_;
    QString path_;
    QUndoStack undo_;
    int mergeSerial_ = 0;
    mutable QHash<QString, ParamSchema> schemaCache_; // "scene:<id>" / "force:<id>"
};

} // namespace telar::desktop
