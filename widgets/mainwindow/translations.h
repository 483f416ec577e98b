#pragma once

// The desktop tool's user-interface languages: English in the sources (its
// plural forms in translations/intentscope_en.ts), German in
// translations/intentscope_de.ts and Japanese in translations/intentscope_ja.ts
// (all compiled into :/i18n by the build, docs/GUI.md "Languages").

#include <QList>
#include <QLocale>
#include <QString>
#include <QStringList>

class QCoreApplication;
class QTranslator;

namespace intentscope::widgets {

/// Installs, for `locale`, the tool's own translation (the English one when
/// the language has none) and Qt's (qtbase, when the system has it) on
/// `app`, which owns them. Returns the installed translators, so a caller
/// can remove them again.
QList<QTranslator*> installTranslations(QCoreApplication& app, const QLocale& locale);

/// The choices of View → Language, as stored in the settings (AppSettings::
/// language): "" (the system's language), then "en", "de", "ja".
QStringList languageChoices();

/// A choice's name in its own language ("Deutsch", "日本語"), so that it can be
/// found whatever language the window is in; "" has no fixed name (the menu
/// translates "System").
QString nativeLanguageName(const QString& choice);

/// The locale the tool runs in for a choice: QLocale::system() for "" and for
/// anything not in languageChoices() (a settings file from a newer version).
QLocale localeForLanguage(const QString& choice);

}  // namespace intentscope::widgets
