#pragma once

// What the fuzz targets share. Each target feeds the fuzzer's bytes to the
// parser the CLI uses for one kind of input file; an InputError is the
// expected answer to bad input (every loader promises to throw that and
// nothing else), so anything else that escapes — std::bad_alloc, an
// std::out_of_range from a library, a crash, a sanitizer report, a hang —
// is a finding.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/common/input_error.h"
#include "engine/scene/scene.h"
#include "engine/study/study.h"

namespace intentscope::fuzz {

inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

template <class F>
void AcceptOrReject(F&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  }
}

/// The paper's scene (resources/scenes/pick-place-12.json), loaded once.
const scene::Scene& DemoScene();

/// The study `intentscope-cli simulate --participants 1 --trials-per-block 1`
/// writes (default seed), simulated once: what the seed corpora of
/// fuzz/make_seeds.cmake were made from, so that mutated labels and
/// manifests still refer to trials and files that exist.
const study::Study& SmallDemoStudy();

/// SmallDemoStudy with every trial cut to its first kTinyTrialFrames frames:
/// a study that loads in well under a millisecond, so that a fuzzer whose
/// every valid input loads a whole study still runs thousands of times a
/// second.
inline constexpr std::size_t kTinyTrialFrames = 36;
study::Study TinyDemoStudy();

}  // namespace intentscope::fuzz
