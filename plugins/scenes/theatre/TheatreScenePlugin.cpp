#include "TheatreScenePlugin.h"

#include "TheatreController.h"
#include "sdk/ClothParams.h"

#include <cmath>
#include <numbers>

namespace telar {

namespace {

QString key(const char* k) {
    return QString::fromLatin1(k);
}

Prop box(const Vec3& centre, const Vec3& half, const QString& color, const QString& texture = {}) {
    Prop p;
    p.kind = Prop::Kind::Box;
    p.a = centre;
    p.b = half;
    p.color = color;
    p.texture = texture;
    return p;
}

} // namespace

ParamSchema TheatreScenePlugin::schema() const {
    ParamSchema s;
    // Heavy velvet, about 0.4 kg/m²: each half 4.3 m wide at rest, 3.9 m tall.
    ClothParamDefaults cloth;
    cloth.columns = 25;
    cloth.rows = 23;
    cloth.width = 4.3;
    cloth.height = 3.95;
    cloth.mass = 6.0;
    cloth.structural = {1000.0, 0.2};
    cloth.bend = {15.0, 0.02};
    cloth.shear = {200.0, 0.05};
    clothparams::addTo(s, cloth, tr("Curtain (each half)"), tr("Mass of each half"));

    const QString stage = tr("Stage");
    s.addDouble(key("railHeight"), tr("Rail height"), stage, 4.2, 0.5, 30.0, QStringLiteral("m"),
                tr("Height of the curtain rail above the stage floor."))
        .step = 0.1;
    s.addDouble(key("closedGather"), tr("Gather when closed"), stage, 0.7, 0.2, 1.0, {},
                tr("Pin spacing over the cloth's rest spacing when the curtain is closed: below "
                   "1 the cloth hangs in folds (seed §5.4: \"a una distancia menor que la que "
                   "les correspondería si la tela estuviese estirada\")."))
        .step = 0.05;
    s.addDouble(key("openGather"), tr("Gather when open"), stage, 0.08, 0.01, 0.5, {},
                tr("Pin spacing over the rest spacing when the curtain is fully open."))
        .step = 0.01;
    s.addDouble(key("pinSpeed"), tr("Pin speed v"), stage, 0.15, 0.0, 10.0, QStringLiteral("m/s"),
                tr("Speed of the second pin; the others move at 0, v, 2v, 4v and 8v from the "
                   "outer edge inwards (seed §5.4)."),
                ApplyMode::Live)
        .step = 0.01;
    s.addDouble(key("overlap"), tr("Centre overlap"), stage, 0.1, -1.0, 1.0, QStringLiteral("m"),
                tr("How far each closed half reaches past the centre line; the halves hang "
                   "one behind the other."))
        .step = 0.05;
    s.addDouble(key("floorFriction"), tr("Floor friction"), stage, 0.5, 0.0, 2.0, {},
                tr("Coulomb coefficient of the stage floor for the hem."), ApplyMode::Live)
        .step = 0.05;

    const QString lookGroup = tr("Look");
    s.addFile(key("curtainTexture"), tr("Curtain texture"), lookGroup,
              QStringLiteral(":/scenes/theatre/textures/velvet.png"),
              tr("Images (*.png *.jpg *.jpeg)"),
              tr("Image over each half; empty for a plain colour."));
    s.addColor(key("curtainColor"), tr("Curtain colour"), lookGroup, QStringLiteral("#ffffff"),
               tr("Tint over the texture, or the colour when there is no texture (e.g. "
                  "#8b0a1a)."),
               ApplyMode::Rebuild);
    s.addColor(key("frameColor"), tr("Proscenium colour"), lookGroup, QStringLiteral("#3d0b12"), {},
               ApplyMode::Rebuild);
    s.addColor(key("trimColor"), tr("Trim colour"), lookGroup, QStringLiteral("#c9a13b"), {},
               ApplyMode::Rebuild);
    return s;
}

QList<SceneAction> TheatreScenePlugin::actions() const {
    using K = SceneAction::Kind;
    return {
        {key("open"), tr("Open"), QStringLiteral("O"), K::Press,
         tr("Draw both halves apart, towards the wings.")},
        {key("close"), tr("Close"), QStringLiteral("C"), K::Press,
         tr("Draw both halves together.")},
        {key("stop"), tr("Stop"), QStringLiteral("S"), K::Press,
         tr("Stop the curtain where it is.")},
    };
}

QList<ForceRef> TheatreScenePlugin::defaultForces() const {
    // Heavy fabric: a high drag of the medium (seed §5.4: "hemos variado el parámetro de
    // rozamiento de la tela para ofrecer mayor resistencia al medio").
    return {{key("gravity"), {}, true},
            {key("drag"), {{key("coefficient"), 1.5}, {key("massProportional"), true}}, true}};
}

SimulationSettings TheatreScenePlugin::defaultSimulation() const {
    // RK4 stays: implicit Euler ends in the same hang (5.8 times faster at 1/60 s, 2.3 at
    // 1/150 s), but its hem overlaps 12-17 cm more after the first second (TheatreTests' gap
    // check), and at 1/60 s Stop lets the pins run one 2 cm step; XPBD hangs 5 cm shorter
    // (docs/solvers.md, "Default solver per scene").
    SimulationSettings s;
    s.integrator = QStringLiteral("rk4");
    s.dt = 1.0 / 600.0;
    s.substeps = 1;
    // Provot's limit at 8 %: opening and closing stretched the curtains 13.4 % over 10 s,
    // the limit holds them to 8.0 % with the same hang (lowest point 0.182 m either way;
    // issue 13: at most 10 % at the defaults, docs/solvers.md).
    s.strainLimit = 0.08;
    return s;
}

bool TheatreScenePlugin::build(const ParamValues& v, SceneBuilder& b) const {
    ClothDesc cb = clothparams::clothDesc(v);
    if (cb.columns < 5) {
        b.fail(QStringLiteral("scene.columns: the theatre curtain needs at least 5 particles "
                              "across, one per pin"));
        return false;
    }
    const double rail = paramDouble(v, key("railHeight"));
    const double top = rail - 0.02;
    const double height = clothparams::height(v);
    if (top - height < -0.5) {
        b.fail(tr("scene.railHeight: each half (%1 m tall) does not fit under a rail %2 m high")
                   .arg(height, 0, 'f', 2)
                   .arg(rail, 0, 'f', 2));
        return false;
    }
    const double gather = paramDouble(v, key("closedGather"));
    const double openGather = std::min(paramDouble(v, key("openGather")), gather);
    const double overlap = paramDouble(v, key("overlap"));
    const double s = cb.spacing;
    const int last = cb.columns - 1;
    // Pin columns: 0, ¼, ½, ¾ and all the way across.
    std::array<int, TheatreController::kPins> pinCol{};
    for (int k = 0; k < TheatreController::kPins; ++k)
        pinCol[k] = static_cast<int>(std::lround(k * last / 4.0));
    // Closed, each half spans gather · rest width from its outer pin to past the centre.
    const double span = gather * s * last;
    const double outer = span - overlap; // |x| of the outer pins

    // Accordion pleats: column i sits at gather · i · s across and ±A deep with a period of
    // four columns, A chosen so that a horizontal structural spring keeps its rest length
    // (√((g s)² + A²) = s).
    const double pleat = s * std::sqrt(std::max(0.0, 1.0 - gather * gather));
    std::vector<TheatreController::Half> halves;
    for (int side = 0; side < 2; ++side) {
        const double inward = side == 0 ? 1.0 : -1.0;
        cb.name = side == 0 ? QStringLiteral("left half") : QStringLiteral("right half");
        // The right half is the left one turned 180° about the y axis: its u runs −x.
        cb.origin = Vec3(-inward * outer, top, 0.0);
        cb.u = Vec3(inward, 0, 0);
        cb.v = Vec3(0, -1, 0);
        cb.pins.clear();
        for (int c : pinCol)
            cb.pins.push_back({c, 0});
        const ClothId cloth = clothparams::addCloth(b, cb, v);
        if (cloth.isNull())
            return false;
        // The halves hang one behind the other (left upstage) so they can overlap.
        const double depth = side == 0 ? -0.6 * pleat - 0.02 : 0.6 * pleat + 0.02;
        std::vector<Vec3> start(static_cast<std::size_t>(cb.columns * cb.rows));
        b.view().positions(cloth, start.data(), static_cast<int>(start.size()));
        for (int j = 0; j < cb.rows; ++j)
            for (int i = 0; i < cb.columns; ++i) {
                Vec3& x = start[static_cast<std::size_t>(j * cb.columns + i)];
                x.x() = -inward * outer + inward * gather * s * i;
                x.z() = depth + pleat * std::sin(0.5 * std::numbers::pi * i);
            }
        b.setStartPositions(cloth, start.data(), static_cast<int>(start.size()));
        TheatreController::Half h;
        h.cloth = cloth;
        h.inward = inward;
        h.outer = inward * (-inward * outer);
        for (int k = 0; k < TheatreController::kPins; ++k) {
            h.pins[k] = {pinCol[k], 0};
            h.closedOffset[k] = gather * s * pinCol[k];
            h.openOffset[k] = openGather * s * pinCol[k];
        }
        halves.push_back(h);
    }

    FloorDesc floor;
    floor.y = 0.0;
    floor.friction = paramDouble(v, key("floorFriction"));
    floor.skin = 0.005;
    const ColliderId floorId = b.addFloor(floor);

    // --- look ------------------------------------------------------------------------
    const QString tex = paramString(v, key("curtainTexture"));
    const QString tint = paramString(v, key("curtainColor"));
    b.addClothLook({tex, tint, true});
    b.addClothLook({tex, tint, true});
    const QString frame = paramString(v, key("frameColor"));
    const QString trim = paramString(v, key("trimColor"));
    const double openHalf = outer + 0.35; // inner edge of the proscenium pillars
    const double frameTop = rail + 0.7;
    // The stage: planks in front of the curtain, darker boards behind.
    b.addProp(box(Vec3(0, -0.06, 1.5), Vec3(openHalf + 2.0, 0.06, 4.0), QStringLiteral("#6b4a2e"),
                  QStringLiteral(":/scenes/theatre/textures/planks.png")));
    // The apron's front face and the orchestra pit's black.
    b.addProp(box(Vec3(0, -0.6, 5.55), Vec3(openHalf + 2.0, 0.6, 0.05), QStringLiteral("#2a1a10")));
    // Proscenium: two pillars and a header, with gold trim along the opening.
    for (double sx : {-1.0, 1.0}) {
        b.addProp(box(Vec3(sx * (openHalf + 0.6), 0.5 * frameTop, 0.45),
                      Vec3(0.6, 0.5 * frameTop, 0.2), frame));
        b.addProp(box(Vec3(sx * (openHalf + 0.03), 0.5 * frameTop, 0.67),
                      Vec3(0.05, 0.5 * frameTop, 0.03), trim));
    }
    b.addProp(box(Vec3(0, frameTop + 0.5, 0.45), Vec3(openHalf + 1.2, 0.5 + 0.02, 0.2), frame));
    b.addProp(box(Vec3(0, frameTop - 0.03, 0.67), Vec3(openHalf + 0.05, 0.05, 0.03), trim));
    // A velvet valance hides the rail.
    b.addProp(box(Vec3(0, rail + 0.3, 0.28), Vec3(openHalf + 0.1, 0.4, 0.04),
                  QStringLiteral("#7d0c19"), tex));
    // The rail itself, for when the valance is lowered.
    Prop rod;
    rod.kind = Prop::Kind::Cylinder;
    rod.a = Vec3(-outer - 0.3, rail, 0.0);
    rod.b = Vec3(outer + 0.3, rail, 0.0);
    rod.radius = 0.03;
    rod.color = QStringLiteral("#2b2b2b");
    b.addProp(rod);
    // Back wall of the stage.
    b.addProp(box(Vec3(0, 0.5 * frameTop, -2.5), Vec3(openHalf + 2.0, 0.5 * frameTop, 0.05),
                  QStringLiteral("#140a0a")));
    // Footlights along the front edge.
    for (int k = 0; k <= 10; ++k) {
        Prop lamp;
        lamp.kind = Prop::Kind::Sphere;
        lamp.a = Vec3(-openHalf + 2.0 * openHalf * k / 10.0, 0.07, 5.3);
        lamp.radius = 0.07;
        lamp.color = QStringLiteral("#ffe29a");
        b.addProp(lamp);
    }
    b.setSky(QStringLiteral("#050303"), QStringLiteral("#1c0f0f"));
    // From the stalls, a little above the stage.
    b.setCamera({Vec3(0.0, 2.4, 12.0), Vec3(0.0, 2.2, 0.0), 40.0});

    b.setController(
        new TheatreController(std::move(halves), floorId, paramDouble(v, key("pinSpeed"))));
    return true;
}

} // namespace telar
