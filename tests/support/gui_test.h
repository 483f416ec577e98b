#pragma once

#include <QGuiApplication>
#include <gtest/gtest.h>

namespace intentscope::testing {

/// True when Qt runs on a real (or Xvfb) display, where OpenGL is available.
inline bool HasGlDisplay() { return QGuiApplication::platformName() == "xcb"; }

}  // namespace intentscope::testing

#define INTENTSCOPE_REQUIRE_GL()                                                          \
  do {                                                                                    \
    if (!::intentscope::testing::HasGlDisplay())                                          \
      GTEST_SKIP() << "skipped: needs an X display with OpenGL (run under xvfb-run -a); " \
                   << "platform is " << QGuiApplication::platformName().toStdString();    \
  } while (false)
