// Needs a function that no library defines: loading with ResolveAllSymbolsHint must fail
// with the loader's "undefined symbol" message instead of crashing later.
#include "BrokenForce.h"

#include <QObject>

extern "C" int telar_test_function_that_is_never_defined(int);

class MissingSymbolPlugin : public QObject, public telar::ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "meta_missing_symbol.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    TELAR_BROKEN_FORCE_BODY("test-missing-symbol")
    std::unique_ptr<telar::physics::Force> create(const telar::ParamValues&,
                                                  quint64 seed) const override {
        const int k = telar_test_function_that_is_never_defined(static_cast<int>(seed));
        return std::make_unique<telar::physics::GravityForce>(telar::physics::Vec3(0, -k, 0));
    }
};

#include "MissingSymbol.moc"
