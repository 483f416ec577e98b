#pragma once

// Access to ../shared (read-only reference data beside the repository) and to
// the repository's own resources from tests. Tests that need ../shared call
// INTENTSCOPE_REQUIRE_SHARED(path) first: where the folder is absent (a clone
// elsewhere) the test is skipped with a message that says so.

#include <filesystem>

#include <gtest/gtest.h>

namespace intentscope::testing {

inline std::filesystem::path SourceDir() { return INTENTSCOPE_SOURCE_DIR; }
inline std::filesystem::path SharedDir() { return INTENTSCOPE_SHARED_DIR; }
inline std::filesystem::path ResourceDir() { return SourceDir() / "resources"; }

}  // namespace intentscope::testing

#define INTENTSCOPE_REQUIRE_SHARED(relative)                                                           \
  do {                                                                                                 \
    if (!std::filesystem::exists(::intentscope::testing::SharedDir() / (relative))) {                  \
      GTEST_SKIP() << "skipped: reference data " << (::intentscope::testing::SharedDir() / (relative)) \
                   << " is absent (../shared is not beside this clone)";                               \
    }                                                                                                  \
  } while (false)
