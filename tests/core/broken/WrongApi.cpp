// Telar's scene IID, but the metadata declares an API version this build does not have.
#include "sdk/PluginIds.h"

#include <QObject>
#include <QtPlugin>

class WrongApiPlugin : public QObject {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID TELAR_SCENE_PLUGIN_IID FILE "meta_wrong_api.json")
};

#include "WrongApi.moc"
