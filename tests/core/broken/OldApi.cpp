// Telar's scene IID, but built for API 1, older than the oldest API this build loads.
#include "sdk/PluginIds.h"

#include <QObject>
#include <QtPlugin>

class OldApiPlugin : public QObject {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "meta_old_api.json")
};

#include "OldApi.moc"
