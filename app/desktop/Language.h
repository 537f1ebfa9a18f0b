#pragma once
#include <QString>

class QMenu;
class QWidget;

namespace telar::desktop::Language {

/// The setting: "system", "en" or "es" (QSettings "language"; TELAR_LANGUAGE overrides it).
QString setting();
void setSetting(const QString& code);
/// The language actually used for a setting ("system" → the system locale's, if translated).
QString resolve(const QString& code);
/// Installs the translator for `code` (the embedded :/i18n/telar_<lang>.qm and Qt's own);
/// every widget then gets QEvent::LanguageChange.
void apply(const QString& code);

/// View ▸ Language: System, English, Español (checkable; switching applies at once).
QMenu* createMenu(QWidget* parent);

} // namespace telar::desktop::Language
