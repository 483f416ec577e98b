// An intention model file, as `train` writes it and `predict`, `evaluate`
// and the GUI read it (intent::LoadIntentionModel: ParseJson, then
// IntentionModelFromJson).

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/common/json_file.h"
#include "engine/intent/intention_model.h"
#include "fuzz/fuzz_support.h"

using namespace intentscope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::AcceptOrReject([&] {
    const std::string file = "model.json";
    intent::IntentionModelFromJson(ParseJson(fuzz::AsText(data, size), file), file);
  });
  return 0;
}
