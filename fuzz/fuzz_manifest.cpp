// A study manifest (study.json), read by study::LoadStudy as every command
// and the GUI read a study. LoadStudy takes a folder, not bytes, and what a
// manifest names (stream files, their sizes and hashes, paths that may
// escape the folder) only means something next to real files, so each input
// is written as the study.json of the tiny demo study (fuzz_support.h),
// saved once in a private folder (on tmpfs when there is one).
//
// The seed manifest must name these very files with their sizes and hashes,
// so this target writes it: with INTENTSCOPE_FUZZ_MANIFEST_SEED=<file> set,
// initialization copies the saved study.json there (make_seeds.cmake).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "engine/study/study_io.h"
#include "fuzz/fuzz_support.h"

using namespace intentscope;
namespace fs = std::filesystem;

namespace {

fs::path g_study;

void RemoveStudy() {
  std::error_code ignored;
  fs::remove_all(g_study.parent_path(), ignored);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
  std::string pattern = (base / "intentscope-fuzz-manifest-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("fuzz_manifest: cannot create " + pattern);
  g_study = fs::path(pattern) / "study";
  std::atexit(RemoveStudy);
  // Without labels: the default labels of the cut trials may end after
  // them, and a study whose labels fail loads nothing further.
  study::SaveStudy(fuzz::TinyDemoStudy(), {}, g_study);
  if (const char* seed = std::getenv("INTENTSCOPE_FUZZ_MANIFEST_SEED"); seed && *seed)
    fs::copy_file(g_study / study::kManifestFileName, seed, fs::copy_options::overwrite_existing);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(g_study / study::kManifestFileName, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out.flush()) std::abort();  // a full tmpfs: every later result would be meaningless
  }
  study::LoadOptions options;
  options.threads = 1;
  fuzz::AcceptOrReject([&] { study::LoadStudy(g_study, options); });
  return 0;
}
