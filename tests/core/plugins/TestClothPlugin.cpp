#include "TestClothPlugin.h"

#include <stdexcept>

using namespace telar;

namespace {

class TestClothController final : public SceneController {
public:
    explicit TestClothController(ClothId cloth) : cloth_(cloth) {}
    void update(SceneContext&, double t, double) override {
        ++updates_;
        lastT_ = t;
    }
    void action(SceneContext& s, const QString& id, bool on) override {
        events_ << QVariantMap{{QStringLiteral("time"), s.time()},
                               {QStringLiteral("id"), id},
                               {QStringLiteral("on"), on}};
        if (id == QLatin1String("release")) // every particle free, the top row too
            for (int j = 0; j < s.rows(cloth_); ++j)
                for (int i = 0; i < s.columns(cloth_); ++i)
                    s.setPinned(cloth_, {i, j}, false);
    }
    bool applyLive(SceneContext&, const QString& key, const QVariant& v) override {
        if (key == QLatin1String("liveLift")) {
            liveLift_ = v.toDouble();
            return true;
        }
        return key == QLatin1String("color");
    }
    QVariantMap saveState() const override {
        return {{QStringLiteral("events"), events_},
                {QStringLiteral("updates"), updates_},
                {QStringLiteral("lastT"), lastT_},
                {QStringLiteral("liveLift"), liveLift_}};
    }

private:
    ClothId cloth_;
    QVariantList events_;
    qlonglong updates_ = 0;
    double lastT_ = -1.0;
    double liveLift_ = 0.0;
};

} // namespace

ParamSchema TestClothPlugin::schema() const {
    ParamSchema s;
    s.addInt(QStringLiteral("width"), QStringLiteral("Width"), QStringLiteral("Cloth"), 6, 2, 64);
    s.addInt(QStringLiteral("height"), QStringLiteral("Height"), QStringLiteral("Cloth"), 5, 2, 64);
    s.addDouble(QStringLiteral("size"), QStringLiteral("Size"), QStringLiteral("Cloth"), 1.0, 0.1,
                10.0, QStringLiteral("m"));
    s.addDouble(QStringLiteral("mass"), QStringLiteral("Mass"), QStringLiteral("Cloth"), 0.5, 0.01,
                100.0, QStringLiteral("kg"));
    s.addDouble(QStringLiteral("stiffness"), QStringLiteral("Stiffness"), QStringLiteral("Springs"),
                200.0, 1.0, 1e6, QStringLiteral("N/m"));
    s.addBool(QStringLiteral("pinTop"), QStringLiteral("Pin top row"), QStringLiteral("Cloth"),
              true);
    s.addVec3(QStringLiteral("offset"), QStringLiteral("Offset"), QStringLiteral("Cloth"),
              Vec3(0, 2, 0), -100.0, 100.0, QStringLiteral("m"));
    s.addEnum(QStringLiteral("style"), QStringLiteral("Style"), QStringLiteral("Look"),
              {{QStringLiteral("plain"), QStringLiteral("Plain")},
               {QStringLiteral("striped"), QStringLiteral("Striped")}},
              QStringLiteral("plain"));
    s.addColor(QStringLiteral("color"), QStringLiteral("Colour"), QStringLiteral("Look"),
               QStringLiteral("#aabbcc"));
    s.addString(QStringLiteral("label"), QStringLiteral("Label"), QStringLiteral("Look"),
                QStringLiteral("cloth"));
    s.addDouble(QStringLiteral("liveLift"), QStringLiteral("Live lift"), QStringLiteral("Live"),
                0.0, -10.0, 10.0, {}, {}, ApplyMode::Live);
    // Declared live, but the controller refuses it: the runner must fall back to a rebuild.
    s.addDouble(QStringLiteral("liveRefused"), QStringLiteral("Live refused"),
                QStringLiteral("Live"), 0.0, -10.0, 10.0, {}, {}, ApplyMode::Live);
    return s;
}

QList<SceneAction> TestClothPlugin::actions() const {
    return {{QStringLiteral("release"),
             QStringLiteral("Release"),
             QStringLiteral("Space"),
             SceneAction::Kind::Press,
             {}},
            {QStringLiteral("hold-lift"),
             QStringLiteral("Lift"),
             QStringLiteral("Up"),
             SceneAction::Kind::Hold,
             {}},
            {QStringLiteral("toggle-pin"),
             QStringLiteral("Toggle pin"),
             QStringLiteral("P"),
             SceneAction::Kind::Toggle,
             {}}};
}

QList<ForceRef> TestClothPlugin::defaultForces() const {
    return {{QStringLiteral("test-push"), {}, true},
            {QStringLiteral("test-wind"), {{QStringLiteral("gusts"), false}}, true}};
}

SimulationSettings TestClothPlugin::defaultSimulation() const {
    SimulationSettings s;
    s.integrator = QStringLiteral("rk4");
    s.dt = 0.005;
    s.substeps = 2;
    s.seed = 7;
    // Built for API 4 (testcloth.json), when SimulationSettings ended before the cloth
    // contact switches: what such a plugin leaves in them is whatever the host's memory held.
    // Set here on purpose, the host must not take them (PluginRegistry::defaultSimulation).
    s.selfCollision = true;
    s.clothCollision = true;
    return s;
}

bool TestClothPlugin::build(const ParamValues& v, SceneBuilder& b) const {
    // The SDK says a plugin must not throw; this one does on purpose, to show the host copes.
    if (paramString(v, QStringLiteral("label")) == QLatin1String("throw"))
        throw std::invalid_argument("label \"throw\" cannot be built");
    ClothDesc d;
    d.name = paramString(v, QStringLiteral("label"));
    d.columns = paramInt(v, QStringLiteral("width"));
    d.rows = paramInt(v, QStringLiteral("height"));
    d.spacing = paramDouble(v, QStringLiteral("size")) / (d.columns - 1);
    d.origin = paramVec3(v, QStringLiteral("offset"));
    d.totalMass = paramDouble(v, QStringLiteral("mass"));
    d.structural.stiffness = paramDouble(v, QStringLiteral("stiffness"));
    if (paramBool(v, QStringLiteral("pinTop")))
        for (int i = 0; i < d.columns; ++i)
            d.pins.push_back({i, 0});
    const ClothId cloth = b.addCloth(d);
    if (cloth.isNull())
        return false;
    ClothLook look;
    look.color = paramString(v, QStringLiteral("color"));
    b.addClothLook(look);
    b.setController(new TestClothController(cloth));
    return true;
}
