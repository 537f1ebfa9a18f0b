// A Qt plugin for some other application: its IID is not Telar's.
#include <QObject>
#include <QtPlugin>

class WrongIidPlugin : public QObject {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID "org.example.NotTelar/1" FILE "meta_wrong_iid.json")
};

#include "WrongIid.moc"
