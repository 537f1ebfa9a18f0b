// The force IID with "kind": "scene" in its metadata.
#include "sdk/PluginIds.h"

#include <QObject>
#include <QtPlugin>

class KindMismatchPlugin : public QObject {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_FORCE_PLUGIN_IID FILE "meta_kind_mismatch.json")
};

#include "KindMismatch.moc"
