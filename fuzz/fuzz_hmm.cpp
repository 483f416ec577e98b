// The files of `intentscope-cli hmm score|fit`: one input read both as a
// model (hmm::LoadHmm) and as sequences (hmm::LoadSequences). When both
// readers accept it (an object may hold a model's fields and "sequences")
// and the widths agree, the model scores the sequences as `hmm score` does:
// a finite score with posteriors that are not finite would print NaN to a
// user, so it aborts (a finding).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "engine/common/json_file.h"
#include "engine/hmm/hmm_json.h"
#include "fuzz/fuzz_support.h"

using namespace intentscope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = "hmm.json";
  fuzz::AcceptOrReject([&] {
    const nlohmann::json json = ParseJson(fuzz::AsText(data, size), file);
    std::optional<hmm::GaussianHmm> model;
    std::vector<Eigen::MatrixXd> sequences;
    fuzz::AcceptOrReject([&] { model = hmm::HmmFromJson(json, file); });
    fuzz::AcceptOrReject([&] { sequences = hmm::SequencesFromJson(json, file); });
    if (!model) return;
    for (const Eigen::MatrixXd& x : sequences) {
      if (x.cols() != model->n_features()) continue;
      const double score = model->Score(x);
      if (std::isfinite(score) && !model->ScoreSamples(x).posteriors.allFinite()) std::abort();
    }
  });
  return 0;
}
