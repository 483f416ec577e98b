#include "engine/common/version.h"

namespace intentscope {

std::string_view EngineVersion() { return INTENTSCOPE_VERSION; }

}  // namespace intentscope
