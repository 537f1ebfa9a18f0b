// Built twice (test_dup_a, test_dup_b) with the same id: the first one found wins.
#include "BrokenForce.h"

#include <QObject>

class DupForcePlugin : public QObject, public telar::ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "meta_dup.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    TELAR_BROKEN_FORCE_BODY
    bool create(const telar::ParamValues&, quint64, telar::ForceSink& out) const override {
        out.gravity({});
        return true;
    }
};

#include "DupForce.moc"
