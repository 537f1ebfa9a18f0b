// The metadata says "test-mismatch-meta", id() says otherwise.
#include "BrokenForce.h"

#include <QObject>

class IdMismatchPlugin : public QObject, public telar::ForcePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "meta_mismatch.json")
    Q_INTERFACES(telar::ForcePlugin)
public:
    TELAR_BROKEN_FORCE_BODY("test-mismatch-code")
    std::unique_ptr<telar::physics::Force> create(const telar::ParamValues&,
                                                  quint64) const override {
        return std::make_unique<telar::physics::GravityForce>();
    }
};

#include "IdMismatch.moc"
