#include "TestClothPlugin.h"

#include "physics/ClothBuilder.h"

#include <stdexcept>

using namespace telar;

namespace {

class TestClothController final : public SceneController {
public:
    explicit TestClothController(double particleInvMass) : invMass_(particleInvMass) {}
    void update(physics::World&, double t, double) override {
        ++updates_;
        lastT_ = t;
    }
    void action(physics::World& w, const QString& id, bool on) override {
        events_ << QVariantMap{{QStringLiteral("time"), w.time()},
                               {QStringLiteral("id"), id},
                               {QStringLiteral("on"), on}};
        if (id == QLatin1String("release"))
            for (double& im : w.state().invMass)
                im = invMass_;
    }
    bool applyLive(physics::World&, const QString& key, const QVariant& v) override {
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
    double invMass_;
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
              physics::Vec3(0, 2, 0), -100.0, 100.0, QStringLiteral("m"));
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
    return s;
}

SceneInstance TestClothPlugin::build(const ParamValues& v) const {
    if (paramString(v, QStringLiteral("label")) == QLatin1String("throw"))
        throw std::invalid_argument("label \"throw\" cannot be built");
    physics::ClothBuilder b;
    b.name = paramString(v, QStringLiteral("label")).toStdString();
    b.width = paramInt(v, QStringLiteral("width"));
    b.height = paramInt(v, QStringLiteral("height"));
    b.sizeAlongU(paramDouble(v, QStringLiteral("size")));
    b.origin = paramVec3(v, QStringLiteral("offset"));
    b.totalMass = paramDouble(v, QStringLiteral("mass"));
    b.structural.stiffness = paramDouble(v, QStringLiteral("stiffness"));
    if (paramBool(v, QStringLiteral("pinTop")))
        for (int i = 0; i < b.width; ++i)
            b.pins.emplace_back(i, 0);
    SceneInstance inst;
    inst.world = std::make_unique<physics::World>();
    b.addTo(*inst.world);
    inst.look.cloths.push_back(ClothLook{});
    inst.look.cloths.back().color = paramString(v, QStringLiteral("color"));
    const double particleMass = b.totalMass / (b.width * b.height);
    inst.controller = std::make_unique<TestClothController>(1.0 / particleMass);
    return inst;
}
