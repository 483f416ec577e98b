#pragma once

#include <QList>
#include <QString>

class QDialog;
class QMainWindow;

namespace intentscope::widgets {

/// One row of Help → Keyboard Shortcuts.
struct ShortcutRow {
  QString menu;      ///< the menu the command is in ("Labels")
  QString command;   ///< its text without mnemonics and ellipsis
  QString shortcut;  ///< every key sequence, native text, comma separated
};

/// Every command with a shortcut in `window`'s menu bar, in menu order: the
/// list is read from the actions themselves, so it cannot drift from them.
QList<ShortcutRow> windowShortcuts(const QMainWindow* window);

/// A dialog (object name "shortcutsDialog") listing windowShortcuts.
QDialog* createShortcutsDialog(QMainWindow* window);

}  // namespace intentscope::widgets
