#pragma once

// Scene <-> JSON (docs/FORMAT.md, "Scene"). Kept apart from scene.h so that
// code using scenes need not see nlohmann::json.

#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "engine/scene/scene.h"

namespace intentscope::scene {

inline constexpr int kSceneSchemaVersion = 1;

/// Parses a scene object as documented in docs/FORMAT.md. `source` names the
/// file in error messages. Throws InputError naming the JSON path of the
/// offending field (e.g. "objects[3].shape.radius").
Scene SceneFromJson(const nlohmann::json& json, const std::string& source);

/// Reads and parses a scene file. Throws InputError (with line and column for
/// JSON syntax errors).
Scene LoadScene(const std::filesystem::path& path);

nlohmann::json SceneToJson(const Scene& scene);

}  // namespace intentscope::scene
