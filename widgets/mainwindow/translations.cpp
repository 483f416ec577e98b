#include "widgets/mainwindow/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace intentscope::widgets {

QList<QTranslator*> installTranslations(QCoreApplication& app, const QLocale& locale) {
  QList<QTranslator*> installed;
  const auto install = [&](const QString& name, const QString& directory, const QLocale& language) {
    auto* translator = new QTranslator(&app);
    if (translator->load(language, name, QStringLiteral("_"), directory) &&
        QCoreApplication::installTranslator(translator)) {
      installed.append(translator);
      return true;
    }
    delete translator;
    return false;
  };
  // A language without a catalogue of its own (or the C locale) gets the
  // English one: the source texts, with English plural forms.
  if (!install(QStringLiteral("intentscope"), QStringLiteral(":/i18n"), locale))
    install(QStringLiteral("intentscope"), QStringLiteral(":/i18n"), QLocale(QLocale::English, QLocale::UnitedStates));
  // Standard dialog buttons, QFileDialog and QCommandLineParser's own texts
  // (Debian: qt6-translations-l10n).
  install(QStringLiteral("qtbase"), QLibraryInfo::path(QLibraryInfo::TranslationsPath), locale);
  return installed;
}

QStringList languageChoices() { return {QString(), QStringLiteral("en"), QStringLiteral("de"), QStringLiteral("ja")}; }

QString nativeLanguageName(const QString& choice) {
  if (choice == QLatin1String("en")) return QStringLiteral("English");
  if (choice == QLatin1String("de")) return QStringLiteral("Deutsch");
  if (choice == QLatin1String("ja")) return QStringLiteral("日本語");
  return {};
}

QLocale localeForLanguage(const QString& choice) {
  // With a country: the number formats (decimal comma) come with the choice.
  if (choice == QLatin1String("en")) return QLocale(QLocale::English, QLocale::UnitedStates);
  if (choice == QLatin1String("de")) return QLocale(QLocale::German, QLocale::Germany);
  if (choice == QLatin1String("ja")) return QLocale(QLocale::Japanese, QLocale::Japan);
  return QLocale::system();
}

}  // namespace intentscope::widgets
