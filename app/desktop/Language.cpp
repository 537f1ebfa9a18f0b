#include "Language.h"

#include <QActionGroup>
#include <QCoreApplication>
#include <QFile>
#include <QHash>
#include <QLibraryInfo>
#include <QLocale>
#include <QMenu>
#include <QSettings>
#include <QTranslator>
#include <QXmlStreamReader>

namespace telar::desktop::Language {

namespace {
const char* kKey = "language";

/// The .qm lookup, then a lookup by source text alone. Some strings are translated
/// through file-local helpers (`tr(s)` = QCoreApplication::translate("CommandLine", s)),
/// which lupdate files under the enclosing namespace or class: the context found at run
/// time then differs from the one in the .ts. The source text still identifies them (the
/// .ts has one translation per source text), so they are looked up in the embedded .ts.
class FallbackTranslator : public QTranslator {
public:
    using QTranslator::QTranslator;
    bool loadSources(const QString& tsPath) {
        bySource_.clear();
        QFile f(tsPath);
        if (!f.open(QIODevice::ReadOnly))
            return false;
        QXmlStreamReader xml(&f);
        QString source;
        while (!xml.atEnd()) {
            xml.readNext();
            if (!xml.isStartElement())
                continue;
            if (xml.name() == QLatin1String("source")) {
                source = xml.readElementText();
            } else if (xml.name() == QLatin1String("translation")) {
                QStringList forms;
                QString text;
                while (!(xml.isEndElement() && xml.name() == QLatin1String("translation")) &&
                       !xml.atEnd()) {
                    xml.readNext();
                    if (xml.isCharacters())
                        text += xml.text();
                    else if (xml.isStartElement() && xml.name() == QLatin1String("numerusform"))
                        forms << xml.readElementText();
                }
                if (forms.isEmpty())
                    forms << text;
                if (!forms.first().isEmpty())
                    bySource_.insert(source, forms);
            }
        }
        return !bySource_.isEmpty();
    }
    QString translate(const char* context, const char* sourceText, const char* disambiguation,
                      int n) const override {
        QString t = QTranslator::translate(context, sourceText, disambiguation, n);
        if (!t.isEmpty() || !sourceText)
            return t;
        const auto it = bySource_.constFind(QString::fromUtf8(sourceText));
        if (it == bySource_.constEnd())
            return {};
        return it->value(n == 1 || it->size() == 1 ? 0 : 1);
    }
    bool isEmpty() const override { return QTranslator::isEmpty() && bySource_.isEmpty(); }

private:
    QHash<QString, QStringList> bySource_;
};

FallbackTranslator* own = nullptr;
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
        own = new FallbackTranslator(app);
        qt = new QTranslator(app);
    }
    QCoreApplication::removeTranslator(own);
    QCoreApplication::removeTranslator(qt);
    if (qt->load(QLocale(lang), QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    const bool qm = own->load(QStringLiteral(":/i18n/telar_%1.qm").arg(lang));
    const bool ts = own->loadSources(QStringLiteral(":/i18n-sources/telar_%1.ts").arg(lang));
    if (qm || ts)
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
