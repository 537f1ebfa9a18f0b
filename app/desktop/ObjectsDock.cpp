#include "ObjectsDock.h"

#include "sdk/ClothParams.h"

#include "Document.h"
#include "ParamForm.h"

#include "io/ObjMesh.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMenu>
#include <QPushButton>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace telar::desktop {

namespace {
using T = SceneObject::Type;
constexpr int kObjectRole = Qt::UserRole + 1; ///< index into the objects, on added rows

QString typeLabel(T t) {
    switch (t) {
    case T::Sphere:
        return ObjectsDock::tr("Sphere");
    case T::Box:
        return ObjectsDock::tr("Box");
    case T::Capsule:
        return ObjectsDock::tr("Capsule");
    case T::Mesh:
        return ObjectsDock::tr("Mesh (OBJ)");
    case T::Cloth:
        break;
    }
    return ObjectsDock::tr("Cloth");
}

QVariantList vec(const physics::Vec3& v) {
    return QVariantList{v.x(), v.y(), v.z()};
}
physics::Vec3 vecOf(const QVariant& v) {
    const QVariantList l = v.toList();
    return l.size() == 3 ? physics::Vec3(l[0].toDouble(), l[1].toDouble(), l[2].toDouble())
                         : physics::Vec3::Zero();
}
} // namespace

ParamSchema objectSchema(SceneObject::Type type) {
    ParamSchema s;
    const QString shape = ObjectsDock::tr("Shape"), contact = ObjectsDock::tr("Contact"),
                  look = ObjectsDock::tr("Look");
    const QString m = QStringLiteral("m");
    switch (type) {
    case T::Sphere:
        s.addVec3(QStringLiteral("center"), ObjectsDock::tr("Centre"), shape,
                  physics::Vec3(0, 0.5, 0), -1e4, 1e4, m);
        s.addDouble(QStringLiteral("radius"), ObjectsDock::tr("Radius"), shape, 0.25, 1e-3, 100, m);
        break;
    case T::Box:
        s.addVec3(QStringLiteral("center"), ObjectsDock::tr("Centre"), shape,
                  physics::Vec3(0, 0.5, 0), -1e4, 1e4, m);
        s.addVec3(QStringLiteral("half"), ObjectsDock::tr("Half extents"), shape,
                  physics::Vec3(0.25, 0.25, 0.25), 1e-3, 100, m);
        break;
    case T::Capsule:
        s.addVec3(QStringLiteral("a"), ObjectsDock::tr("End A"), shape, physics::Vec3(0, 0.25, 0),
                  -1e4, 1e4, m);
        s.addVec3(QStringLiteral("b"), ObjectsDock::tr("End B"), shape, physics::Vec3(0, 0.75, 0),
                  -1e4, 1e4, m);
        s.addDouble(QStringLiteral("radius"), ObjectsDock::tr("Radius"), shape, 0.25, 1e-3, 100, m);
        break;
    case T::Mesh:
        s.addVec3(QStringLiteral("center"), ObjectsDock::tr("Offset"), shape,
                  physics::Vec3(0, 0, 0), -1e4, 1e4, m,
                  ObjectsDock::tr("Added to every vertex of the file"));
        s.addDouble(QStringLiteral("scale"), ObjectsDock::tr("Scale"), shape, 1.0, 1e-6, 1e6, {},
                    ObjectsDock::tr("Metres per unit of the file"));
        s.addDouble(QStringLiteral("thickness"), ObjectsDock::tr("Thickness"), contact, 0.004, 0.0,
                    0.1, m, ObjectsDock::tr("The cloth stays this far from the mesh's triangles"));
        break;
    case T::Cloth:
        s.addVec3(QStringLiteral("center"), ObjectsDock::tr("Centre"), shape,
                  physics::Vec3(0, 1.5, 0), -1e4, 1e4, m);
        s.addDouble(QStringLiteral("width"), ObjectsDock::tr("Width"), shape, 1.0, 1e-3, 100, m);
        s.addDouble(QStringLiteral("height"), ObjectsDock::tr("Height"), shape, 1.0, 1e-3, 100, m);
        s.addInt(QStringLiteral("columns"), ObjectsDock::tr("Columns"), shape, 16, 2, 256);
        s.addInt(QStringLiteral("rows"), ObjectsDock::tr("Rows"), shape, 16, 2, 256);
        s.addBool(QStringLiteral("horizontal"), ObjectsDock::tr("Horizontal"), shape, true,
                  ObjectsDock::tr("In the xz plane (else upright, in xy)"));
        s.addDouble(QStringLiteral("mass"), ObjectsDock::tr("Mass"), shape, 0.5, 1e-4, 1e4,
                    QStringLiteral("kg"));
        s.addBool(QStringLiteral("pinTop"), ObjectsDock::tr("Pin first row"), shape, false);
        clothparams::addFabricChoice(s, shape);
        break;
    }
    if (type != T::Cloth)
        s.addDouble(QStringLiteral("friction"), ObjectsDock::tr("Friction μ"), contact, 0.3, 0.0,
                    10.0, {}, ObjectsDock::tr("Coulomb friction of cloth on it"));
    s.addColor(QStringLiteral("color"), ObjectsDock::tr("Colour"), look, QStringLiteral("#8fb3d9"));
    return s;
}

ParamValues objectValues(const SceneObject& o) {
    return {{QStringLiteral("center"), vec(o.center)},
            {QStringLiteral("radius"), o.radius},
            {QStringLiteral("half"), vec(o.half)},
            {QStringLiteral("a"), vec(o.a)},
            {QStringLiteral("b"), vec(o.b)},
            {QStringLiteral("scale"), o.scale},
            {QStringLiteral("thickness"), o.thickness},
            {QStringLiteral("friction"), o.friction},
            {QStringLiteral("width"), o.width},
            {QStringLiteral("height"), o.height},
            {QStringLiteral("columns"), o.columns},
            {QStringLiteral("rows"), o.rows},
            {QStringLiteral("horizontal"), o.horizontal},
            {QStringLiteral("mass"), o.mass},
            {QStringLiteral("pinTop"), o.pinTop},
            {QStringLiteral("fabric"), o.fabric},
            {QStringLiteral("color"), o.color}};
}

bool setObjectValue(SceneObject* o, const QString& key, const QVariant& v) {
    if (!objectSchema(o->type).find(key))
        return false;
    if (key == QLatin1String("center"))
        o->center = vecOf(v);
    else if (key == QLatin1String("radius"))
        o->radius = v.toDouble();
    else if (key == QLatin1String("half"))
        o->half = vecOf(v);
    else if (key == QLatin1String("a"))
        o->a = vecOf(v);
    else if (key == QLatin1String("b"))
        o->b = vecOf(v);
    else if (key == QLatin1String("scale"))
        o->scale = v.toDouble();
    else if (key == QLatin1String("thickness"))
        o->thickness = v.toDouble();
    else if (key == QLatin1String("friction"))
        o->friction = v.toDouble();
    else if (key == QLatin1String("width"))
        o->width = v.toDouble();
    else if (key == QLatin1String("height"))
        o->height = v.toDouble();
    else if (key == QLatin1String("columns"))
        o->columns = v.toInt();
    else if (key == QLatin1String("rows"))
        o->rows = v.toInt();
    else if (key == QLatin1String("horizontal"))
        o->horizontal = v.toBool();
    else if (key == QLatin1String("mass"))
        o->mass = v.toDouble();
    else if (key == QLatin1String("pinTop"))
        o->pinTop = v.toBool();
    else if (key == QLatin1String("fabric"))
        o->fabric = v.toString();
    else if (key == QLatin1String("color"))
        o->color = v.toString();
    else
        return false;
    return true;
}

ObjectsDock::ObjectsDock(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* buttons = new QHBoxLayout;
    add_ = new QToolButton(this);
    add_->setObjectName(QStringLiteral("addObjectButton"));
    add_->setText(tr("Add"));
    add_->setToolTip(tr("Add an object to the scene"));
    add_->setPopupMode(QToolButton::InstantPopup);
    add_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    auto* menu = new QMenu(add_);
    for (T t : {T::Sphere, T::Box, T::Capsule, T::Cloth}) {
        QAction* a = menu->addAction(typeLabel(t));
        a->setObjectName(QStringLiteral("addObject:") + objectTypeName(t));
        connect(a, &QAction::triggered, this, [this, t] { addObject(t); });
    }
    QAction* mesh = menu->addAction(tr("Mesh from OBJ File…"));
    mesh->setObjectName(QStringLiteral("addObject:mesh"));
    connect(mesh, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Add a Mesh Collider"),
                                                          QString(), tr("Wavefront OBJ (*.obj)"));
        QString error;
        if (!path.isEmpty() && !addMesh(path, &error))
            Q_EMIT problem(tr("Mesh"), error);
    });
    add_->setMenu(menu);
    remove_ = new QPushButton(tr("Remove"), this);
    remove_->setObjectName(QStringLiteral("removeObjectButton"));
    remove_->setToolTip(tr("Remove the selected object (the scene's own cannot be removed)"));
    connect(remove_, &QPushButton::clicked, this, [this] {
        if (const int k = selectedObject(); k >= 0)
            doc_->removeObject(k);
    });
    buttons->addWidget(add_);
    buttons->addWidget(remove_);
    buttons->addStretch(1);
    layout->addLayout(buttons);

    tree_ = new QTreeWidget(this);
    tree_->setObjectName(QStringLiteral("objectsTree"));
    tree_->setColumnCount(2);
    tree_->setHeaderLabels({tr("Name"), tr("Type")});
    tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    tree_->setMinimumHeight(120);
    ownRoot_ = new QTreeWidgetItem(tree_, {tr("In the scene")});
    addedRoot_ = new QTreeWidgetItem(tree_, {tr("Added")});
    for (QTreeWidgetItem* root : {ownRoot_, addedRoot_}) {
        root->setFlags(Qt::ItemIsEnabled);
        root->setExpanded(true);
    }
    layout->addWidget(tree_, 1);
    connect(tree_, &QTreeWidget::itemSelectionChanged, this, [this] {
        rebuildForm();
        Q_EMIT objectSelected(selectedObject());
    });
    connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
        if (filling_ || column != 0 || !item->data(0, kObjectRole).isValid())
            return;
        const int k = item->data(0, kObjectRole).toInt();
        if (k < 0 || k >= doc_->description().objects.size())
            return;
        SceneObject o = doc_->description().objects[k];
        o.name = item->text(0).trimmed().left(200);
        doc_->setObject(k, o, QStringLiteral("name"));
        doc_->endEdit();
    });
    formLayout_ = new QVBoxLayout;
    layout->addLayout(formLayout_);
    refresh();
}

void ObjectsDock::setScene(const SceneInfoPtr& info) {
    scene_ = info;
    fillSceneRows();
}

void ObjectsDock::fillSceneRows() {
    filling_ = true;
    qDeleteAll(ownRoot_->takeChildren());
    if (scene_) {
        const std::size_t added = static_cast<std::size_t>(
            std::count_if(doc_->description().objects.cbegin(), doc_->description().objects.cend(),
                          [](const SceneObject& o) { return o.type == T::Cloth; }));
        const std::size_t own = scene_->cloths.size() >= added ? scene_->cloths.size() - added : 0;
        for (std::size_t k = 0; k < own; ++k) {
            auto* item = new QTreeWidgetItem(ownRoot_, {scene_->cloths[k].name, tr("Cloth")});
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
            item->setToolTip(
                0,
                tr("%1 × %2 particles").arg(scene_->cloths[k].width).arg(scene_->cloths[k].height));
        }
        std::size_t addedSpheres = static_cast<std::size_t>(
            std::count_if(doc_->description().objects.cbegin(), doc_->description().objects.cend(),
                          [](const SceneObject& o) { return o.type == T::Sphere; }));
        const std::size_t bodies = scene_->look.bodies.size();
        for (std::size_t k = 0; k + addedSpheres < bodies; ++k) {
            auto* item = new QTreeWidgetItem(ownRoot_, {tr("Sphere %1").arg(k + 1), tr("Body")});
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        }
        for (const QString& kind : scene_->obstacles) {
            const QString label = kind == QLatin1String("floor")      ? tr("Floor")
                                  : kind == QLatin1String("cylinder") ? tr("Pole")
                                                                      : kind;
            auto* item = new QTreeWidgetItem(ownRoot_, {label, tr("Obstacle")});
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        }
    }
    filling_ = false;
}

void ObjectsDock::refresh() {
    const int keep = selectedObject();
    filling_ = true;
    qDeleteAll(addedRoot_->takeChildren());
    const QList<SceneObject>& objects = doc_->description().objects;
    for (qsizetype k = 0; k < objects.size(); ++k) {
        const SceneObject& o = objects[k];
        auto* item = new QTreeWidgetItem(
            addedRoot_, {o.name.isEmpty() ? typeLabel(o.type) : o.name, typeLabel(o.type)});
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable);
        item->setData(0, kObjectRole, static_cast<int>(k));
        if (o.type == T::Mesh)
            item->setToolTip(0, o.file);
    }
    addedRoot_->setExpanded(true);
    filling_ = false;
    fillSceneRows();
    if (keep >= 0 && keep < objects.size())
        selectObject(keep);
    // The same object still selected: its values into the form as it is (it may be the form
    // whose edit led here, so it must not be deleted now); another one: a new form.
    const int k = selectedObject();
    if (form_ && k == formFor_ && k >= 0 && k < objects.size() && formType_ == objects[k].type)
        form_->setValues(objectValues(objects[k]));
    else
        rebuildForm();
    remove_->setEnabled(k >= 0);
}

int ObjectsDock::selectedObject() const {
    const QList<QTreeWidgetItem*> items = tree_->selectedItems();
    if (items.isEmpty() || !items[0]->data(0, kObjectRole).isValid())
        return -1;
    return items[0]->data(0, kObjectRole).toInt();
}

void ObjectsDock::selectObject(int index) {
    for (int k = 0; k < addedRoot_->childCount(); ++k)
        if (addedRoot_->child(k)->data(0, kObjectRole).toInt() == index) {
            tree_->setCurrentItem(addedRoot_->child(k));
            return;
        }
}

void ObjectsDock::rebuildForm() {
    const int k = selectedObject();
    remove_->setEnabled(k >= 0);
    if (k == formFor_ && form_)
        return;
    formFor_ = k;
    if (form_) {
        form_->hide();
        form_->deleteLater(); // it may be the sender of the signal that led here
        form_ = nullptr;
    }
    if (k < 0 || k >= doc_->description().objects.size())
        return;
    const SceneObject& o = doc_->description().objects[k];
    formType_ = o.type;
    form_ = new ParamForm(objectSchema(o.type), QStringLiteral("object."), this);
    form_->setObjectName(QStringLiteral("objectForm"));
    form_->setValues(objectValues(o));
    connect(form_, &ParamForm::edited, this, [this, k](const QString& path, const QVariant& v) {
        if (k >= doc_->description().objects.size())
            return;
        SceneObject changed = doc_->description().objects[k];
        const QString key = path.mid(QStringLiteral("object.").size());
        if (setObjectValue(&changed, key, v))
            doc_->setObject(k, changed, key);
    });
    connect(form_, &ParamForm::editFinished, doc_, [this] { doc_->endEdit(); });
    formLayout_->addWidget(form_);
}

void ObjectsDock::addObject(SceneObject::Type type) {
    SceneObject o;
    o.type = type;
    int same = 1;
    for (const SceneObject& other : doc_->description().objects)
        same += other.type == type ? 1 : 0;
    o.name = QStringLiteral("%1 %2").arg(typeLabel(type)).arg(same);
    if (type == T::Cloth)
        o.center = physics::Vec3(0, 1.5, 0);
    doc_->addObject(o);
    selectObject(static_cast<int>(doc_->description().objects.size()) - 1);
}

bool ObjectsDock::addMesh(const QString& path, QString* error) {
    const Result<TriangleMesh> mesh = readObjMesh(path);
    if (!mesh)
        return mesh.into(error);
    SceneObject o;
    o.type = T::Mesh;
    o.file = QFileInfo(path).absoluteFilePath();
    o.name = QFileInfo(path).completeBaseName();
    o.center = physics::Vec3::Zero();
    doc_->addObject(o);
    selectObject(static_cast<int>(doc_->description().objects.size()) - 1);
    return true;
}

} // namespace telar::desktop
