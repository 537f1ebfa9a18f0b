#pragma once
// The name of one editable value of a scene, as `--set`, the scene file's error messages, the
// undo commands and the forms write it: "scene.<key>", "force.<index>.<key>",
// "force.<index>.enabled" or "simulation.<key>". Parsed here and nowhere else.
#include "util/Result.h"

#include <QString>

namespace telar {

class ParamPath {
public:
    enum class Root { Scene, Force, Simulation };

    /// Checks the shape only (a known root, a non-empty key, a force index >= 0); whether the
    /// key or the force exists is the scene's business.
    static Result<ParamPath> parse(const QString& text);
    static ParamPath scene(const QString& key) { return {Root::Scene, -1, key}; }
    static ParamPath force(int index, const QString& key) { return {Root::Force, index, key}; }
    static ParamPath simulation(const QString& key) { return {Root::Simulation, -1, key}; }

    Root root() const { return root_; }
    /// The force's index in the scene's list; -1 for the other roots.
    int forceIndex() const { return force_; }
    const QString& key() const { return key_; }
    /// force.<index>.enabled, the switch of a force rather than one of its parameters.
    bool isForceSwitch() const;
    /// "scene.", "force.3.", "simulation." (the prefix of the schemas' messages).
    QString prefix() const;
    QString toString() const { return prefix() + key_; }
    bool operator==(const ParamPath&) const = default;

    /// The accepted forms, for messages.
    static QString help();

private:
    ParamPath(Root r, int f, QString k) : root_(r), force_(f), key_(std::move(k)) {}
    Root root_ = Root::Scene;
    int force_ = -1;
    QString key_;
};

} // namespace telar
