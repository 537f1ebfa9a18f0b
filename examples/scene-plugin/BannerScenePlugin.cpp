#include "BannerScenePlugin.h"

#include "BannerController.h"

#include <cmath>

namespace telar::examples {

namespace {
QString key(const char* k) {
    return QString::fromLatin1(k);
}
} // namespace

ParamSchema BannerScenePlugin::schema() const {
    ParamSchema s;
    // columns, rows, width, height, totalMass and the three spring families, with the same
    // keys, labels and ranges as every other scene (values found by trial for a 1.6 m banner).
    ClothParamDefaults d;
    d.columns = 25;
    d.rows = 17;
    d.width = 1.6;
    d.height = 1.1;
    d.mass = 0.3;
    d.structural = {600.0, 0.08};
    d.bend = {6.0, 0.002};
    d.shear = {200.0, 0.03};
    clothparams::addTo(s, d, tr("Banner"));
    s.addInt(key("rings"), tr("Rings"), tr("Banner"), 5, 2, 64, {},
             tr("Pinned points spread evenly along the top edge, both corners included."));
    s.addDouble(key("poleHeight"), tr("Pole height"), tr("Pole"), 2.0, 0.1, 50.0,
                QStringLiteral("m"), tr("Height of the pole the banner hangs from."))
        .step = 0.1;
    s.addColor(key("color"), tr("Colour"), tr("Look"), QStringLiteral("#c8402a"), {},
               ApplyMode::Rebuild);
    return s;
}

QList<SceneAction> BannerScenePlugin::actions() const {
    SceneAction release;
    release.id = key("release");
    release.label = tr("Release the right rings");
    release.defaultKey = QStringLiteral("R");
    release.kind = SceneAction::Kind::Press;
    release.tooltip = tr("Lets the rings of the right half go; the banner swings from the left.");
    return {release};
}

QList<ForceRef> BannerScenePlugin::defaultForces() const {
    // Ids of force plugins; values left out take that plugin's defaults.
    return {{key("gravity"), {}, true},
            {key("drag"), {{key("coefficient"), 0.05}, {key("massProportional"), true}}, true}};
}

SimulationSettings BannerScenePlugin::defaultSimulation() const {
    SimulationSettings s;
    s.integrator = QStringLiteral("xpbd");
    s.dt = 1.0 / 60.0;
    s.solverSubsteps = 16;
    return s;
}

bool BannerScenePlugin::build(const ParamValues& v, SceneBuilder& b) const {
    const int columns = paramInt(v, key("columns"));
    const int rings = paramInt(v, key("rings"));
    if (rings > columns) {
        // A refusal is a message naming the value, never an exception.
        b.fail(tr("scene.rings: %1 rings on a top edge of %2 particles").arg(rings).arg(columns));
        return false;
    }
    const double width = paramDouble(v, key("width"));
    const double pole = paramDouble(v, key("poleHeight"));
    if (clothparams::height(v) >= pole) {
        b.fail(tr("scene.height: the banner would reach the ground; raise the pole"));
        return false;
    }

    // The cloth hangs in the x-y plane: particle (0, 0) is its top-left corner, u along +x,
    // v down. clothDesc fills the grid, size, mass and springs from the values.
    ClothDesc base;
    base.name = key("banner");
    base.origin = Vec3(-0.5 * width, pole, 0.0);
    base.u = Vec3(1, 0, 0);
    base.v = Vec3(0, -1, 0);
    QList<GridPoint> right;
    for (int k = 0; k < rings; ++k) {
        const int i = static_cast<int>(std::lround(k * (columns - 1) / double(rings - 1)));
        base.pins << GridPoint{i, 0};
        if (2 * i > columns - 1)
            right << GridPoint{i, 0};
    }
    const ClothId cloth = b.addCloth(clothparams::clothDesc(v, base));
    if (cloth.isNull())
        return false; // the builder recorded why

    ClothLook cl;
    cl.color = paramString(v, key("color"));
    b.addClothLook(cl);
    Prop rod;
    rod.kind = Prop::Kind::Cylinder;
    rod.a = Vec3(-0.5 * width - 0.1, pole + 0.02, 0.0);
    rod.b = Vec3(0.5 * width + 0.1, pole + 0.02, 0.0);
    rod.radius = 0.02;
    rod.color = QStringLiteral("#6b4f2a");
    b.addProp(rod);
    CameraSpec camera;
    camera.position = Vec3(0.0, pole - 0.4, 3.2);
    camera.target = Vec3(0.0, pole - 0.6, 0.0);
    b.setCamera(camera);

    b.setController(new BannerController(cloth, right));
    return true;
}

} // namespace telar::examples
