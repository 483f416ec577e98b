#pragma once

#include <string_view>

namespace intentscope {

/// The engine's semantic version ("major.minor.patch"), as written into model
/// files and reports so that results can be traced to the code that made them.
std::string_view EngineVersion();

}  // namespace intentscope
