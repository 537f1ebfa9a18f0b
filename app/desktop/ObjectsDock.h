#pragma once
#include "SceneInfo.h"

#include "params/ParamSchema.h"
#include "scene/Authoring.h"

#include <QWidget>

class QTreeWidget;
class QTreeWidgetItem;
class QPushButton;
class QToolButton;
class QVBoxLayout;

namespace telar::desktop {

class Document;
class ParamForm;

/// The Objects dock: what the scene holds — its own cloths and bodies (read-only rows, from
/// the scene shown) and the objects the user added (SceneDescription::objects) — with Add
/// (sphere, box, capsule, cloth, mesh from an OBJ file), Remove, renaming in place, and a
/// form for the selected object's values (typed coordinates). Every change is an undoable
/// edit of the document; the scene is rebuilt with it.
class ObjectsDock : public QWidget {
    Q_OBJECT
public:
    explicit ObjectsDock(Document* doc, QWidget* parent = nullptr);

    void setScene(const SceneInfoPtr& info);
    /// The added objects' rows and the form again from the document (after any change).
    void refresh();
    /// Index into SceneDescription::objects of the selected row, -1 when none is.
    int selectedObject() const;
    void selectObject(int index);
    /// Adds an object of this type with sensible defaults (a mesh needs a file: addMesh()).
    void addObject(SceneObject::Type type);
    /// Adds a mesh collider from an OBJ file; false (and *error says why, naming the file
    /// and the line) when the file cannot be used.
    bool addMesh(const QString& path, QString* error);
    QTreeWidget* tree() const { return tree_; }
    ParamForm* form() const { return form_; }

Q_SIGNALS:
    void objectSelected(int index);
    /// Something the user should be told (a mesh file that cannot be used).
    void problem(const QString& title, const QString& text);

private:
    void rebuildForm();
    void fillSceneRows();

    Document* doc_;
    SceneInfoPtr scene_;
    QTreeWidget* tree_ = nullptr;
    QTreeWidgetItem* ownRoot_ = nullptr;
    QTreeWidgetItem* addedRoot_ = nullptr;
    QToolButton* add_ = nullptr;
    QPushButton* remove_ = nullptr;
    QVBoxLayout* formLayout_ = nullptr;
    ParamForm* form_ = nullptr;
    int formFor_ = -2; ///< the object the form shows (-1 none), to keep it across refreshes
    SceneObject::Type formType_ = SceneObject::Type::Sphere;
    bool filling_ = false;
};

/// The editable values of an object of this type, with units and the file reader's ranges.
ParamSchema objectSchema(SceneObject::Type type);
ParamValues objectValues(const SceneObject& o);
/// Sets one value (a key of objectSchema()); false for a key the type does not have.
bool setObjectValue(SceneObject* o, const QString& key, const QVariant& v);

} // namespace telar::desktop
