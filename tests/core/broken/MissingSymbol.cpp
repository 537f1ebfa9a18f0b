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
    TELAR_BROKEN_FORCE_BODY
    bool create(const telar::ParamValues&, quint64 seed, telar::ForceSink& out) const override {
        const int k = telar_test_function_that_is_never_defined(static_cast<int>(seed));
        out.gravity({telar::Vec3(0, -k, 0)});
        return true;
    }
};

#include "MissingSymbol.moc"
