// intentscope-cli scene FILE: validate a scene file and list its objects.

#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "engine/scene/scene_json.h"

namespace intentscope::cli {

void AddSceneCommand(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("scene", "Validate a scene file and list its objects");
  cmd->add_option("file", *file, "Scene JSON file")->required();
  cmd->callback([file] {
    const scene::Scene s = scene::LoadScene(*file);
    std::cout << fmt::format("scene '{}': {} objects ({} pickable, {} placeable)\n", s.name(), s.size(),
                             s.pickables().size(), s.placeables().size());
    for (const scene::SceneObject& o : s.objects()) {
      const auto& p = o.pose.position;
      std::cout << fmt::format("  {:<12} {:<10} at ({:+.3f}, {:+.3f}, {:+.3f}) m\n", o.id, scene::ToString(o.kind),
                               p.x(), p.y(), p.z());
    }
  });
}

}  // namespace intentscope::cli
