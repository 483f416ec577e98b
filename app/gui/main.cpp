// intentscope: the desktop tool. Composition only; see widgets/.

#include <QApplication>

#include "engine/common/version.h"
#include "widgets/mainwindow/main_window.h"

int main(int argc, char* argv[]) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Intentscope");
  QApplication::setApplicationName("intentscope");
  QApplication::setApplicationVersion(QString::fromUtf8(intentscope::EngineVersion().data()));

  intentscope::widgets::MainWindow window;
  window.show();
  return QApplication::exec();
}
