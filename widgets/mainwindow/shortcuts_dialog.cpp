#include "widgets/mainwindow/shortcuts_dialog.h"

#include <QAction>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QTableWidget>
#include <QVBoxLayout>

namespace intentscope::widgets {
namespace {

QString plainText(QString text) {
  // Japanese puts the accelerator after the text, "ファイル(&F)": drop it whole.
  static const QRegularExpression trailingAccelerator(QStringLiteral("\\(&[^&)]\\)"));
  text.remove(trailingAccelerator);
  text.remove(QLatin1Char('&'));
  if (text.endsWith(QStringLiteral("…"))) text.chop(1);
  return text;
}

void collect(const QMenu* menu, const QString& path, QList<ShortcutRow>& rows) {
  for (const QAction* action : menu->actions()) {
    if (action->isSeparator()) continue;
    if (action->menu() != nullptr) {
      collect(action->menu(), path + QStringLiteral(" → ") + plainText(action->text()), rows);
      continue;
    }
    QStringList keys;
    for (const QKeySequence& key : action->shortcuts()) keys.append(key.toString(QKeySequence::NativeText));
    if (!keys.isEmpty()) rows.append({path, plainText(action->text()), keys.join(QStringLiteral(", "))});
  }
}

}  // namespace

QList<ShortcutRow> windowShortcuts(const QMainWindow* window) {
  QList<ShortcutRow> rows;
  for (const QAction* top : window->menuBar()->actions())
    if (top->menu() != nullptr) collect(top->menu(), plainText(top->text()), rows);
  return rows;
}

QDialog* createShortcutsDialog(QMainWindow* window) {
  auto* dialog = new QDialog(window);
  dialog->setObjectName("shortcutsDialog");
  dialog->setWindowTitle(QCoreApplication::translate("ShortcutsDialog", "Keyboard Shortcuts"));
  auto* table = new QTableWidget(dialog);
  table->setObjectName("shortcutsTable");
  table->setColumnCount(3);
  table->setHorizontalHeaderLabels({QCoreApplication::translate("ShortcutsDialog", "Menu"),
                                    QCoreApplication::translate("ShortcutsDialog", "Command"),
                                    QCoreApplication::translate("ShortcutsDialog", "Shortcut")});
  const QList<ShortcutRow> rows = windowShortcuts(window);
  table->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < rows.size(); ++r) {
    table->setItem(r, 0, new QTableWidgetItem(rows[r].menu));
    table->setItem(r, 1, new QTableWidgetItem(rows[r].command));
    table->setItem(r, 2, new QTableWidgetItem(rows[r].shortcut));
  }
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->verticalHeader()->hide();
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->horizontalHeader()->setStretchLastSection(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
  QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(table);
  layout->addWidget(buttons);
  dialog->resize(560, 620);
  return dialog;
}

}  // namespace intentscope::widgets
