#include "widgets/mainwindow/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace intentscope::widgets {

QList<QTranslator*> installTranslations(QCoreApplication& app, const QLocale& locale) {
  QList<QTranslator*> installed;
  const auto install = [&](const QString& name, const QString& directory) {
    auto* translator = new QTranslator(&app);
    if (translator->load(locale, name, QStringLiteral("_"), directory) && QCoreApplication::installTranslator(translator)) {
      installed.append(translator);
    } else {
      delete translator;
    }
  };
  install(QStringLiteral("intentscope"), QStringLiteral(":/i18n"));
  install(QStringLiteral("qtbase"), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
  return installed;
}

}  // namespace intentscope::widgets
