#include "StripsScenePlugin.h"

#include "StripsController.h"
#include "sdk/ClothParams.h"
#include "sdk/Random.h"

#include <algorithm>
#include <numeric>

namespace telar {

namespace {

QString key(const char* k) {
    return QString::fromLatin1(k);
}

/// Most particles a strips scene may have in all: keeps a typo from allocating gigabytes.
constexpr long kMaxParticles = 200000;

} // namespace

ParamSchema StripsScenePlugin::schema() const {
    ParamSchema s;
    // A light fabric ribbon, 15 cm × 75 cm, 12 g (about 0.1 kg/m²).
    ClothParamDefaults cloth;
    cloth.columns = 4;
    cloth.rows = 16;
    cloth.width = 0.15;
    cloth.height = 0.75;
    cloth.mass = 0.012;
    cloth.maxWidth = 5.0;
    cloth.structural = {20.0, 0.002};
    cloth.bend = {1.0, 0.0005};
    cloth.shear = {5.0, 0.0005};
    clothparams::addTo(s, cloth, tr("Strips"), tr("Mass per strip"));

    const QString poles = tr("Poles");
    s.addInt(key("poleCount"), tr("Poles"), poles, 4, 1, 12, {},
             tr("Horizontal poles, one behind the other, each a little higher."));
    s.addInt(key("stripsPerPole"), tr("Strips per pole"), poles, 8, 1, 64);
    s.addDouble(key("poleLength"), tr("Pole length"), poles, 4.2, 0.2, 50.0, QStringLiteral("m"))
        .step = 0.1;
    s.addDouble(key("poleHeight"), tr("Height of the front pole"), poles, 2.9, 0.3, 50.0,
                QStringLiteral("m"))
        .step = 0.1;
    s.addDouble(key("poleRise"), tr("Rise per pole"), poles, 0.3, 0.0, 5.0, QStringLiteral("m"),
                tr("Each pole further back hangs this much higher, so that every strip is in "
                   "view."))
        .step = 0.05;
    s.addDouble(key("poleSpacing"), tr("Spacing"), poles, 0.8, 0.05, 10.0, QStringLiteral("m"),
                tr("Distance between neighbouring poles, front to back."))
        .step = 0.05;
    s.addColor(key("poleColor"), tr("Colour"), poles, QStringLiteral("#2f2f33"), {},
               ApplyMode::Rebuild);

    const QString release = tr("Release");
    s.addInt(key("releaseBatch"), tr("Strips per press"), release, 3, 1, 768, tr("strips"),
             tr("How many strips each press of Release lets go."), ApplyMode::Live);
    s.addEnum(key("releaseOrder"), tr("Order"), release,
              {{key("shuffled"), tr("Shuffled")},
               {key("front-first"), tr("Front pole first")},
               {key("left-first"), tr("Left to right")}},
              key("shuffled"), tr("Which strips go first."));
    s.addInt(key("releaseSeed"), tr("Shuffle seed"), release, 7, 0, 1000000, {},
             tr("The same seed gives the same shuffled order."));

    const QString floor = tr("Floor");
    s.addDouble(key("floorWidth"), tr("Width (x)"), floor, 6.0, 0.2, 100.0, QStringLiteral("m"),
                tr("The floor is a finite rectangle: past its edges there is nothing."))
        .step = 0.1;
    s.addDouble(key("floorShift"), tr("Downwind shift"), floor, 0.6, -50.0, 50.0,
                QStringLiteral("m"),
                tr("x of the floor's centre: the strips drift downwind (+x) as they fall."))
        .step = 0.1;
    s.addDouble(key("floorDepth"), tr("Depth (z)"), floor, 4.0, 0.2, 100.0, QStringLiteral("m"))
        .step = 0.1;
    s.addDouble(key("floorFriction"), tr("Friction"), floor, 0.2, 0.0, 2.0, {},
                tr("Coulomb coefficient: the wind must beat it to drag the strips across "
                   "(seed §5.5)."),
                ApplyMode::Live)
        .step = 0.05;
    s.addColor(key("floorColor"), tr("Colour"), floor, QStringLiteral("#f6f5ef"), {},
               ApplyMode::Rebuild);

    const QString lookGroup = tr("Look");
    s.addColor(key("stripTint"), tr("Strip tint"), lookGroup, QStringLiteral("#ffffff"),
               tr("Multiplies the strips' icon textures."), ApplyMode::Rebuild);
    s.addColor(key("skyTop"), tr("Sky, top"), lookGroup, QStringLiteral("#0b1026"), {},
               ApplyMode::Rebuild);
    s.addColor(key("skyBottom"), tr("Sky, bottom"), lookGroup, QStringLiteral("#000000"),
               tr("The void under the floor."), ApplyMode::Rebuild);
    return s;
}

QList<SceneAction> StripsScenePlugin::actions() const {
    using K = SceneAction::Kind;
    return {
        {key("release"), tr("Release"), QStringLiteral("R"), K::Press,
         tr("Let the next strips go.")},
        {key("release-all"), tr("Release all"), QStringLiteral("Shift+R"), K::Press,
         tr("Let every strip still hanging go.")},
    };
}

QList<ForceRef> StripsScenePlugin::defaultForces() const {
    // The wind blows along the poles (+x), so the hanging strips, seen edge-on, flutter and
    // lean downwind rather than fly like flags; its skin friction is what drags a strip
    // lying flat on the floor, so it is set well above the floor's Coulomb friction
    // (c_t w² ≈ 0.34 N/m² against μ ρ g ≈ 0.21 N/m² for these 0.1 kg/m² strips; in the lulls
    // they stop).
    ForceRef wind{key("wind"),
                  {{key("velocity"), vec3ToVariant(Vec3(2.2, 0.0, 0.4))},
                   {key("rampTime"), 2.0},
                   {key("turbulence"), 0.35},
                   {key("tangentCoeff"), 0.07},
                   {key("gusts"), true},
                   {key("gustMeanInterval"), 2.5},
                   {key("gustDuration"), 0.8},
                   {key("gustFloor"), 0.35}},
                  true};
    return {{key("gravity"), {}, true}, {key("drag"), {{key("coefficient"), 0.05}}, true}, wind};
}

SimulationSettings StripsScenePlugin::defaultSimulation() const {
    // Implicit Euler at 1/60 s hangs within 2 mm of RK4 at 1/600 s in a quarter of the time
    // (docs/solvers.md, "Default solver per scene").
    SimulationSettings s;
    s.integrator = QStringLiteral("implicit");
    s.dt = 1.0 / 60.0;
    s.substeps = 1;
    // Provot's limit at 5 %: released and blown across the floor the strips stretched 30 %
    // over 10 s; the limit holds them to 7 % (issue 13: at most 10 % at the defaults,
    // docs/solvers.md). 8 % held them only to 12 %: implicit Euler overshoots the limit
    // within a step.
    s.strainLimit = 0.05;
    return s;
}

bool StripsScenePlugin::build(const ParamValues& v, SceneBuilder& b) const {
    const int poleCount = paramInt(v, key("poleCount"));
    const int perPole = paramInt(v, key("stripsPerPole"));
    ClothDesc cb = clothparams::clothDesc(v);
    const long total = static_cast<long>(poleCount) * perPole * cb.columns * cb.rows;
    if (total > kMaxParticles) {
        b.fail(tr("scene: %1 poles × %2 strips × %3×%4 particles is %5 particles, above the "
                  "maximum %6")
                   .arg(poleCount)
                   .arg(perPole)
                   .arg(cb.columns)
                   .arg(cb.rows)
                   .arg(total)
                   .arg(kMaxParticles));
        return false;
    }
    const double poleLength = paramDouble(v, key("poleLength"));
    const double stripWidth = paramDouble(v, key("width"));
    const double pitch = poleLength / perPole;
    if (stripWidth > pitch * 1.001) {
        b.fail(tr("scene.width: %1 strips %2 m wide do not fit side by side on a %3 m pole")
                   .arg(perPole)
                   .arg(stripWidth, 0, 'g', 3)
                   .arg(poleLength, 0, 'g', 3));
        return false;
    }
    const double poleRadius = 0.03;
    const double h0 = paramDouble(v, key("poleHeight"));
    const double rise = paramDouble(v, key("poleRise"));
    const double spacing = paramDouble(v, key("poleSpacing"));

    const QString tint = paramString(v, key("stripTint"));
    std::vector<StripsController::Strip> strips;
    // Front pole (p = 0) nearest the viewer (largest z) and lowest.
    for (int p = 0; p < poleCount; ++p) {
        const double z = 0.5 * (poleCount - 1) * spacing - p * spacing;
        const double y = h0 + p * rise;
        Prop pole;
        pole.kind = Prop::Kind::Cylinder;
        pole.a = Vec3(-0.5 * poleLength - 0.15, y, z);
        pole.b = Vec3(0.5 * poleLength + 0.15, y, z);
        pole.radius = poleRadius;
        pole.color = paramString(v, key("poleColor"));
        b.addProp(pole);
        for (int k = 0; k < perPole; ++k) {
            cb.name = QStringLiteral("strip %1.%2").arg(p + 1).arg(k + 1);
            const double cx = -0.5 * poleLength + (k + 0.5) * pitch;
            cb.origin = Vec3(cx - 0.5 * stripWidth, y - poleRadius - 0.005, z);
            cb.u = Vec3(1, 0, 0);
            cb.v = Vec3(0, -1, 0);
            cb.pins.clear();
            for (int i = 0; i < cb.columns; ++i)
                cb.pins.push_back({i, 0});
            StripsController::Strip st;
            st.cloth = clothparams::addCloth(b, cb, v);
            if (st.cloth.isNull())
                return false;
            st.columns = cb.columns;
            strips.push_back(st);
            // Neighbours get different icons; each pole starts further along the set.
            const int icon = (k + 5 * p) % kIconCount;
            b.addClothLook({QStringLiteral(":/scenes/strips/icons/icon%1.png")
                                .arg(icon, 2, 10, QLatin1Char('0')),
                            tint, true});
        }
    }

    // The tatami: a finite white floor; beyond its edges, the void.
    const double fw = paramDouble(v, key("floorWidth"));
    const double fd = paramDouble(v, key("floorDepth"));
    FloorDesc floor;
    floor.y = 0.0;
    const double fx = paramDouble(v, key("floorShift"));
    floor.xMin = fx - 0.5 * fw;
    floor.xMax = fx + 0.5 * fw;
    floor.zMin = -0.5 * fd;
    floor.zMax = 0.5 * fd;
    floor.friction = paramDouble(v, key("floorFriction"));
    floor.skin = 0.003;
    const ColliderId floorId = b.addFloor(floor);

    // A thin slab, so that its edges read as edges from any angle.
    Prop slab;
    slab.kind = Prop::Kind::Box;
    slab.a = Vec3(fx, -0.04, 0.0);
    slab.b = Vec3(0.5 * fw, 0.04, 0.5 * fd);
    slab.color = paramString(v, key("floorColor"));
    b.addProp(slab);
    b.setSky(paramString(v, key("skyTop")), paramString(v, key("skyBottom")));
    // From the front left, looking downwind: the poles, the floor and its far edge.
    b.setCamera({Vec3(-4.0, 2.3, 5.6), Vec3(0.6, 1.5, -0.2), 50.0});

    // Release order.
    std::vector<int> order(strips.size());
    std::iota(order.begin(), order.end(), 0);
    const QString how = paramString(v, key("releaseOrder"));
    if (how == QLatin1String("shuffled")) {
        SplitMix64 rng(static_cast<std::uint64_t>(paramInt(v, key("releaseSeed"))) *
                           0x9E3779B97F4A7C15ull +
                       1);
        for (std::size_t i = order.size(); i > 1; --i) {
            const auto j = static_cast<std::size_t>(rng.uniform() * static_cast<double>(i));
            std::swap(order[i - 1], order[std::min(j, i - 1)]);
        }
    } else if (how == QLatin1String("left-first")) {
        std::stable_sort(order.begin(), order.end(),
                         [perPole](int x, int y) { return x % perPole < y % perPole; });
    } // front-first: the build order already is pole by pole from the front

    b.setController(new StripsController(std::move(strips), std::move(order), floorId,
                                         paramInt(v, key("releaseBatch"))));
    return true;
}

} // namespace telar
