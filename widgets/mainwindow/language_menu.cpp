#include "widgets/mainwindow/language_menu.h"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QMenu>
#include <QMessageBox>
#include <QTranslator>

#include "widgets/mainwindow/translations.h"

namespace intentscope::widgets {
namespace {
constexpr auto kContext = "LanguageMenu";
// QT_TRANSLATE_NOOP: the note is looked up in two catalogues, so its source
// text is needed once, as data.
constexpr auto kNote = QT_TRANSLATE_NOOP("LanguageMenu", "The language changes the next time Intentscope starts.");
}  // namespace

QString languageNote(const QString& choice) {
  const QString here = QCoreApplication::translate(kContext, kNote);
  QTranslator chosen;
  if (!chosen.load(localeForLanguage(choice), QStringLiteral("intentscope"), QStringLiteral("_"),
                   QStringLiteral(":/i18n")))
    return here;
  QString there = chosen.translate(kContext, kNote);
  if (there.isEmpty()) there = QString::fromUtf8(kNote);  // the English catalogue has plural forms only
  return there == here ? here : here + QLatin1Char('\n') + there;
}

QMenu* createLanguageMenu(QWidget* parent, QString* choice, bool dialogs,
                          std::function<void(const QString& note)> status) {
  auto* menu = new QMenu(QCoreApplication::translate("LanguageMenu", "&Language"), parent);
  menu->setObjectName(QStringLiteral("languageMenu"));
  auto* group = new QActionGroup(menu);
  group->setExclusive(true);
  for (const QString& language : languageChoices()) {
    const QString name =
        language.isEmpty() ? QCoreApplication::translate("LanguageMenu", "&System") : nativeLanguageName(language);
    QAction* action = menu->addAction(name);
    action->setObjectName(QStringLiteral("language-%1").arg(language.isEmpty() ? QStringLiteral("system") : language));
    action->setCheckable(true);
    action->setData(language);
    group->addAction(action);
    QObject::connect(action, &QAction::triggered, menu, [parent, choice, dialogs, status, language] {
      if (*choice == language) return;
      *choice = language;
      const QString note = languageNote(language);
      status(note);
      if (!dialogs) return;
      auto* box = new QMessageBox(QMessageBox::Information, QCoreApplication::translate("LanguageMenu", "Language"),
                                  note, QMessageBox::Ok, parent);
      box->setObjectName(QStringLiteral("languageNote"));
      box->setAttribute(Qt::WA_DeleteOnClose);
      box->open();
    });
  }
  // The settings are loaded after the menus are built: check on opening.
  const auto check = [menu, choice] {
    for (QAction* action : menu->actions()) action->setChecked(action->data().toString() == *choice);
  };
  check();
  QObject::connect(menu, &QMenu::aboutToShow, menu, check);
  return menu;
}

}  // namespace intentscope::widgets
