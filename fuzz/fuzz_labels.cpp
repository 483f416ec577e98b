// A labels file checked against its study, as LoadStudy, `labels check` and
// the GUI read it: the syntax (LabelsFileFromCsv), then every rule against
// the study (LabelsFromCsv), on the small demo study the seeds came from.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/study/label_rules.h"
#include "engine/study/study_io.h"
#include "fuzz/fuzz_support.h"

using namespace intentscope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const study::Study& study = fuzz::SmallDemoStudy();
  const std::string file = "labels.csv";
  fuzz::AcceptOrReject([&] {
    const study::LabelsFile read = study::LabelsFileFromCsv(fuzz::AsText(data, size), file);
    // What `labels check` reports: every rule, no exception.
    study::CheckLabels(study, read.labels);
  });
  fuzz::AcceptOrReject([&] { study::LabelsFromCsv(fuzz::AsText(data, size), file, study); });
  return 0;
}
