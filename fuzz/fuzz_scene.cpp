// A scene file, as `intentscope-cli scene` and every study manifest read it
// (scene::LoadScene: ParseJson, then SceneFromJson).

#include <cstddef>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "engine/common/json_file.h"
#include "engine/scene/scene_json.h"
#include "fuzz/fuzz_support.h"

using namespace intentscope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::AcceptOrReject([&] {
    const std::string file = "scene.json";
    scene::SceneFromJson(ParseJson(fuzz::AsText(data, size), file), file);
  });
  return 0;
}
