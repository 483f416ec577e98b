#pragma once

// Finding where a field sits in a JSON text, so that errors about a
// well-formed but wrong manifest can name a line and column although
// nlohmann::json keeps no positions. Internal to engine/study; only used on
// the error path, so it rescans the text.

#include <cstddef>
#include <string_view>

#include "engine/common/json_file.h"  // TextPosition, PositionOfOffset

namespace intentscope::study {

/// Position of the value at `path` in `text`, a path as written in our error
/// fields: keys joined by '.', array elements as "[i]", e.g.
/// "participants[0].blocks[2].trials[5].frames"; "" is the root value. If the
/// path does not exist (a missing field), the position of the deepest
/// enclosing value that does; {1, 1} if the text is not JSON.
TextPosition LocateJsonPath(std::string_view text, std::string_view path);

}  // namespace intentscope::study
