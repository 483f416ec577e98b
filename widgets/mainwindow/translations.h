#pragma once

// The desktop tool's user-interface languages: English in the sources,
// German in translations/intentscope_de.ts (compiled into :/i18n by the
// build, docs/GUI.md "Languages").

#include <QList>
#include <QLocale>

class QCoreApplication;
class QTranslator;

namespace intentscope::widgets {

/// Installs, for `locale`, the tool's own translation (when there is one)
/// and Qt's (qtbase, when the system has it) on `app`, which owns them.
/// Returns the installed translators (none for English), so a caller can
/// remove them again.
QList<QTranslator*> installTranslations(QCoreApplication& app, const QLocale& locale);

}  // namespace intentscope::widgets
