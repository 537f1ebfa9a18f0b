#include "Language.h"

#include <QActionGroup>
#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QMenu>
#include <QSettings>
#include <QTranslator>

namespace telar::desktop::Language {

namespace {
const char* kKey = "language";
QTranslator* own = nullptr;
QTranslator* qt = nullptr;
} // namespace

QString setting() {
    const QString env = qEnvironmentVariable("TELAR_LANGUAGE");
    if (!env.isEmpty())
        return env;
    return QSettings().value(QLatin1String(kKey), QStringLiteral("system")).toString();
}

void setSetting(const QString& code) {
    QSettings().setValue(QLatin1String(kKey), code);
}

QString resolve(const QString& code) {
    if (code == QLatin1String("en") || code == QLatin1String("es"))
        return code;
    const QString sys = QLocale::system().name().section(QLatin1Char('_'), 0, 0);
    return sys == QLatin1String("es") ? sys : QStringLiteral("en");
}

void apply(const QString& code) {
    const QString lang = resolve(code);
    QCoreApplication* app = QCoreApplication::instance();
    if (!own) {
        own = new QTranslator(app);
        qt = new QTranslator(app);
    }
    QCoreApplication::removeTranslator(own);
    QCoreApplication::removeTranslator(qt);
    if (qt->load(QLocale(lang), QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    if (own->load(QStringLiteral(":/i18n/telar_%1.qm").arg(lang)))
        QCoreApplication::installTranslator(own);
    QLocale::setDefault(
        QLocale(lang == QLatin1String("es") ? QStringLiteral("es_ES") : QStringLiteral("en_US")));
}

QMenu* createMenu(QWidget* parent) {
    auto* menu = new QMenu(QCoreApplication::translate("Language", "&Language"), parent);
    menu->setObjectName(QStringLiteral("menuLanguage"));
    auto* group = new QActionGroup(menu);
    const QString current = setting();
    const struct {
        const char* code;
        QString text;
    } items[] = {{"system", QCoreApplication::translate("Language", "&System")},
                 {"en", QStringLiteral("English")}, // each language in its own name
                 {"es", QStringLiteral("Español")}};
    for (const auto& it : items) {
        QAction* a = menu->addAction(it.text);
        a->setObjectName(QStringLiteral("language:") + QLatin1String(it.code));
        a->setCheckable(true);
        a->setChecked(current == QLatin1String(it.code));
        group->addAction(a);
        QObject::connect(a, &QAction::triggered, menu, [code = QString::fromLatin1(it.code)] {
            setSetting(code);
            apply(code);
        });
    }
    return menu;
}

} // namespace telar::desktop::Language
