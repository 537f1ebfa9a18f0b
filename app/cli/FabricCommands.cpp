// fabrics, measure: the fabric library and the textile tests of telar-cli.
#include "ArgParser.h"
#include "ExitCodes.h"

#include "physics/Cantilever.h"
#include "physics/Drape.h"
#include "plugin/PluginRegistry.h"
#include "plugin/SceneHost.h"
#include "runner/SceneAssembly.h"
#include "sdk/FabricLibrary.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace telar::cli {

namespace {

void printJson(const QJsonObject& o) {
    std::cout << QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString();
}

std::string num(double v, int precision = 4) {
    return QString::number(v, 'g', precision).toStdString();
}

QJsonObject sourceJson(const FabricLibrary& lib, const QString& id) {
    const QJsonObject s = lib.sources().value(id).toObject();
    return QJsonObject{{QStringLiteral("id"), id},
                       {QStringLiteral("cite"), s.value(QLatin1String("cite"))},
                       {QStringLiteral("kind"), s.value(QLatin1String("kind"))}};
}

QJsonObject presetJson(const FabricLibrary& lib, const FabricPreset& p) {
    const FabricDesc& v = p.values;
    QJsonArray sources, illustrative;
    for (const QString& id : p.sources())
        sources.append(sourceJson(lib, id));
    QJsonObject values;
    for (const auto& [key, unit] : FabricLibrary::valueKeys()) {
        const FabricValueOrigin o = p.origins.value(key);
        QJsonObject e{{QStringLiteral("unit"), unit}};
        if (o.illustrative) {
            e.insert(QStringLiteral("illustrative"), true);
            illustrative.append(key);
        } else {
            e.insert(QStringLiteral("source"), o.source);
        }
        if (!o.how.isEmpty())
            e.insert(QStringLiteral("how"), o.how);
        values.insert(key, e);
    }
    return QJsonObject{
        {QStringLiteral("id"), p.id},
        {QStringLiteral("name"), p.name},
        {QStringLiteral("name_es"), p.nameEs},
        {QStringLiteral("areal_density_kg_m2"), v.arealDensity},
        {QStringLiteral("bending_rigidity_Nm"),
         QJsonObject{{QStringLiteral("warp"), v.bendingWarp},
                     {QStringLiteral("weft"), v.bendingWeft}}},
        {QStringLiteral("tensile_stiffness_N_m"),
         QJsonObject{{QStringLiteral("warp"), v.tensileWarp},
                     {QStringLiteral("weft"), v.tensileWeft}}},
        {QStringLiteral("shear_rigidity_N_m"), v.shearRigidity},
        {QStringLiteral("damping_time_s"), v.dampingTime},
        {QStringLiteral("thickness_m"), v.thickness},
        {QStringLiteral("sources"), sources},
        {QStringLiteral("illustrative"), illustrative},
        {QStringLiteral("values"), values},
    };
}

const FabricLibrary& library() {
    const FabricLibrary& lib = FabricLibrary::builtIn();
    if (lib.presets().isEmpty())
        throw std::runtime_error("the built-in fabric library could not be read");
    return lib;
}

const FabricPreset& presetOrThrow(const std::string& id) {
    const FabricLibrary& lib = library();
    if (const FabricPreset* p = lib.find(QString::fromStdString(id)))
        return *p;
    std::string known;
    for (const FabricPreset& p : lib.presets())
        known += (known.empty() ? "" : ", ") + p.id.toStdString();
    throw UsageError("--fabric: unknown fabric '" + id + "' (known: " + known + ")");
}

/// The internal-force model's force for the measurement (--model), from its plugin; the
/// registry is kept for as long as the forces made from it live.
struct ModelChoice {
    std::string id; ///< "springs" or a cloth model plugin's id
    std::shared_ptr<PluginRegistry> registry;

    /// Sets the setup's model, its force and an explicit solver; nothing for springs.
    template <class Setup> void applyTo(Setup& s) const {
        if (id == "springs")
            return;
        s.model = id;
        s.solver = "symplectic";
        auto reg = registry;
        const QString model = QString::fromStdString(id);
        s.modelForce = [reg, model]() -> std::unique_ptr<physics::Force> {
            // The test settles a static shape under its own drag (Cantilever.cpp, Drape.cpp):
            // the fabric's stiffness-proportional damping would only bound the explicit step.
            auto f =
                SceneAssembly::makeClothModel(*reg, model, {{QStringLiteral("damping"), false}});
            if (!f)
                throw std::runtime_error(f.error().toStdString());
            return std::move(f.value());
        };
    }
};

ModelChoice chooseModel(const std::string& id) {
    ModelChoice m{id, nullptr};
    if (id == "springs")
        return m;
    m.registry = std::make_shared<PluginRegistry>();
    m.registry->scanDefault();
    std::string known = "springs";
    for (const PluginInfo& i : m.registry->clothModels()) {
        known += ", " + i.id.toStdString();
        if (i.id.toStdString() == id)
            return m;
    }
    throw UsageError("--model: unknown internal-force model '" + id + "' (known: " + known +
                     "; telar-cli plugins lists the cloth models)");
}

/// Wall time of a measurement and its time per physics step.
struct Timing {
    double wall = 0.0;
    double perStep = 0.0;
};

int runDrape(const ArgParser& p, const FabricPreset& preset, const ModelChoice& modelChoice) {
    const std::string& model = modelChoice.id;
    if (p.has("direction"))
        throw UsageError("--direction: the drape test has none (its specimen is a disc)");
    physics::DrapeSetup s;
    s.fabric = physicsFabric(preset.values);
    s.spacing = p.number("spacing", 5.0, 2.0, 30.0) * 1e-3;
    if (p.has("duration"))
        s.duration = p.number("duration", 0.0, 0.1, 120.0);
    modelChoice.applyTo(s);
    const auto start = std::chrono::steady_clock::now();
    const physics::DrapeResult r = physics::measureDrape(s);
    Timing time;
    time.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    time.perStep = r.steps > 0 ? time.wall / static_cast<double>(r.steps) : 0.0;
    if (!r.healthy) {
        std::cerr << "telar-cli measure: the specimen's simulation became unhealthy: " << r.issue
                  << "\n";
        return kExitUnhealthy;
    }
    if (p.flag("json")) {
        QJsonObject o{
            {QStringLiteral("test"), QStringLiteral("drape")},
            {QStringLiteral("fabric"), preset.id},
            {QStringLiteral("model"), QString::fromStdString(model)},
            {QStringLiteral("spacing_m"), s.spacing},
            {QStringLiteral("specimen_diameter_m"), s.specimenDiameter},
            {QStringLiteral("disc_diameter_m"), s.discDiameter},
            {QStringLiteral("drape_coefficient"), r.drapeCoefficient},
            {QStringLiteral("nodes"), r.nodes},
            {QStringLiteral("shadow_area_m2"), r.shadowArea},
            {QStringLiteral("specimen_area_m2"), r.specimenArea},
            {QStringLiteral("disc_area_m2"), r.discArea},
            {QStringLiteral("simulated_s"), r.simulated},
            {QStringLiteral("steps"), static_cast<double>(r.steps)},
            {QStringLiteral("wall_s"), time.wall},
            {QStringLiteral("wall_us_per_step"), time.perStep * 1e6},
        };
        if (p.flag("profile")) {
            QJsonArray prof;
            for (const double v : r.profile)
                prof.append(v);
            o.insert(QStringLiteral("profile_m"), prof);
        }
        printJson(o);
        return kExitOk;
    }
    std::printf("drape (Cusick; ISO 9073-9), %s, %s, spacing %s mm, %s s settled\n",
                preset.id.toStdString().c_str(), model.c_str(), num(s.spacing * 1e3).c_str(),
                num(r.simulated, 3).c_str());
    std::printf("  drape coefficient  %.3f\n", r.drapeCoefficient);
    std::printf("  nodes              %d\n", r.nodes);
    std::printf("  shadow area        %s cm² (specimen %s, disc %s)\n",
                num(r.shadowArea * 1e4, 5).c_str(), num(r.specimenArea * 1e4, 5).c_str(),
                num(r.discArea * 1e4, 5).c_str());
    std::printf("  time               %s s (%ld steps, %s µs each)\n", num(time.wall, 3).c_str(),
                r.steps, num(time.perStep * 1e6, 3).c_str());
    return kExitOk;
}

} // namespace

int runFabrics(const std::vector<std::string>& args) {
    ArgParser p(args, {}, {"json"});
    if (!p.positional().empty())
        throw UsageError("unexpected argument '" + p.positional()[0] + "'");
    const FabricLibrary& lib = library();
    if (p.flag("json")) {
        QJsonArray list;
        for (const FabricPreset& f : lib.presets())
            list.append(presetJson(lib, f));
        printJson(QJsonObject{{QStringLiteral("fabrics"), list}});
        return kExitOk;
    }
    const QString lang = QLocale().name();
    std::printf("%-22s %-40s %8s %17s  %s\n", "id", "name", "g/m²", "B warp/weft µN·m", "sources");
    for (const FabricPreset& f : lib.presets()) {
        std::string src;
        for (const QString& s : f.sources())
            src += (src.empty() ? "" : ", ") + s.toStdString();
        bool anyIllustrative = false;
        for (const FabricValueOrigin& o : f.origins)
            anyIllustrative = anyIllustrative || o.illustrative;
        if (anyIllustrative)
            src += src.empty() ? "illustrative" : " (+ illustrative values)";
        const std::string bend =
            num(f.values.bendingWarp * 1e6, 3) + " / " + num(f.values.bendingWeft * 1e6, 3);
        std::printf("%-22s %-40s %8s %17s  %s\n", f.id.toStdString().c_str(),
                    f.displayName(lang).toStdString().c_str(),
                    num(f.values.arealDensity * 1e3, 4).c_str(), bend.c_str(), src.c_str());
    }
    std::printf("\nsources:\n");
    for (auto it = lib.sources().begin(); it != lib.sources().end(); ++it)
        std::printf(
            "  %s: %s [%s]\n", it.key().toStdString().c_str(),
            it.value().toObject().value(QLatin1String("cite")).toString().toStdString().c_str(),
            it.value().toObject().value(QLatin1String("kind")).toString().toStdString().c_str());
    return kExitOk;
}

int runMeasure(const std::vector<std::string>& args) {
    ArgParser p(args, {"fabric", "spacing", "model", "direction", "duration"}, {"json", "profile"});
    if (p.positional().size() != 1)
        throw UsageError("needs one test: cantilever or drape");
    const std::string test = p.positional()[0];
    if (test != "cantilever" && test != "drape")
        throw UsageError("unknown test '" + test + "' (cantilever, drape)");
    if (!p.value("fabric"))
        throw UsageError("--fabric ID is required (telar-cli fabrics lists them)");
    const FabricPreset& preset = presetOrThrow(*p.value("fabric"));
    const ModelChoice modelChoice = chooseModel(p.string("model", "springs"));
    const std::string& model = modelChoice.id;
    if (test == "drape")
        return runDrape(p, preset, modelChoice);
    if (p.has("duration"))
        throw UsageError("--duration: the cantilever settles each try for as long as it needs");
    const std::string direction = p.string("direction", "warp");
    if (direction != "warp" && direction != "weft")
        throw UsageError("--direction: '" + direction + "' is not warp or weft");
    physics::CantileverSetup s;
    s.fabric = physicsFabric(preset.values);
    s.spacing = p.number("spacing", 5.0, 0.5, 50.0) * 1e-3;
    s.alongWeft = direction == "weft";
    modelChoice.applyTo(s);
    const auto start = std::chrono::steady_clock::now();
    const physics::CantileverResult r = physics::measureCantilever(s);
    Timing time;
    time.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    time.perStep = r.steps > 0 ? time.wall / static_cast<double>(r.steps) : 0.0;
    if (!r.healthy) {
        std::cerr << "telar-cli measure: the strip's simulation became unhealthy\n";
        return kExitUnhealthy;
    }
    const double errorPercent = 100.0 * (r.bendingLength / r.expectedLength - 1.0);
    if (p.flag("json")) {
        printJson(QJsonObject{
            {QStringLiteral("test"), QStringLiteral("cantilever")},
            {QStringLiteral("fabric"), preset.id},
            {QStringLiteral("direction"), QString::fromStdString(direction)},
            {QStringLiteral("model"), QString::fromStdString(model)},
            {QStringLiteral("spacing_m"), s.spacing},
            {QStringLiteral("strip_width_m"), s.stripWidth},
            {QStringLiteral("angle_deg"), s.angleDegrees},
            {QStringLiteral("overhang_m"), r.overhang},
            {QStringLiteral("bending_length_m"), r.bendingLength},
            {QStringLiteral("flexural_rigidity_Nm"), r.flexuralRigidity},
            {QStringLiteral("expected_bending_length_m"), r.expectedLength},
            {QStringLiteral("error_percent"), errorPercent},
            {QStringLiteral("tip_angle_deg"), r.tipAngleDegrees},
            {QStringLiteral("simulations"), r.simulations},
            {QStringLiteral("steps"), static_cast<double>(r.steps)},
            {QStringLiteral("wall_s"), time.wall},
            {QStringLiteral("wall_us_per_step"), time.perStep * 1e6},
        });
        return kExitOk;
    }
    std::printf("cantilever (Peirce; ASTM D1388), %s along the %s, %s, spacing %s mm\n",
                preset.id.toStdString().c_str(), direction.c_str(), model.c_str(),
                num(s.spacing * 1e3).c_str());
    std::printf("  overhang l            %s mm (tip %s° below the edge)\n",
                num(r.overhang * 1e3, 5).c_str(), num(r.tipAngleDegrees, 4).c_str());
    std::printf("  bending length c=l/2  %s mm\n", num(r.bendingLength * 1e3, 5).c_str());
    std::printf("  flexural rigidity G   %s µN·m\n", num(r.flexuralRigidity * 1e6, 5).c_str());
    std::printf("  expected (B/w)^(1/3)  %s mm (%+.2f %%)\n",
                num(r.expectedLength * 1e3, 5).c_str(), errorPercent);
    std::printf("  time                  %s s (%d strips, %ld steps, %s µs each)\n",
                num(time.wall, 3).c_str(), r.simulations, r.steps,
                num(time.perStep * 1e6, 3).c_str());
    return kExitOk;
}

} // namespace telar::cli
