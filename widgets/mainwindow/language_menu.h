#pragma once

// View → Language (docs/GUI.md "Languages").

#include <functional>

#include <QString>

class QMenu;
class QWidget;

namespace intentscope::widgets {

/// The Language menu: System, English, Deutsch, 日本語 (each in its own
/// language, so a researcher finds theirs in a window they cannot read),
/// exclusive, checked at `*choice` whenever it opens. Choosing one stores it
/// in `*choice` (AppSettings::language, saved at close) and reports a note:
/// the language changes at the next start — the widgets set their texts once,
/// when they are built, so there is no live switch. The note goes to
/// `status` and, with `dialogs`, also into a message box; it is in the
/// window's language and, when that differs, also in the chosen one.
/// Actions are named "language-system", "language-en", "language-de", "language-ja".
QMenu* createLanguageMenu(QWidget* parent, QString* choice, bool dialogs,
                          std::function<void(const QString& note)> status);

/// The note of a choice, in the running language and, if different, in the
/// chosen one's (from its catalogue in :/i18n).
QString languageNote(const QString& choice);

}  // namespace intentscope::widgets
