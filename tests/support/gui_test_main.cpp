// main() for GUI tests: one QApplication for the whole binary. With no display
// (DISPLAY unset) it falls back to Qt's offscreen platform, where tests that
// need OpenGL skip themselves; `make test` runs the suite under Xvfb.

#include <cstdlib>

#include <QApplication>
#include <gtest/gtest.h>

int main(int argc, char** argv) {
  if (std::getenv("DISPLAY") == nullptr && std::getenv("QT_QPA_PLATFORM") == nullptr)
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  QApplication::setOrganizationName("IntentscopeTests");
  QApplication::setApplicationName("intentscope-tests");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
