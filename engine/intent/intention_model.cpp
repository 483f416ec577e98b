#include "engine/intent/intention_model.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/atomic_file.h"
#include "engine/common/input_error.h"
#include "engine/hmm/hmm_json.h"

namespace intentscope::intent {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "intentscope.intention-model";

json SummaryToJson(const FitSummary& s) {
  return {{"sequences", s.sequences},
          {"iterations", s.iterations},
          {"converged", s.converged},
          {"log_likelihood", std::isfinite(s.log_likelihood) ? json(s.log_likelihood) : json(nullptr)}};
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void Fail(const std::string& field, const std::string& problem) const {
    throw InputError(source_, 0, 0, field, problem);
  }
  const json& Get(const json& obj, const std::string& prefix, const char* key) const {
    const std::string field = prefix.empty() ? key : prefix + "." + key;
    if (!obj.is_object()) Fail(prefix, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) Fail(field, "missing field");
    return *it;
  }
  double Number(const json& obj, const std::string& prefix, const char* key) const {
    const json& v = Get(obj, prefix, key);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      Fail(prefix.empty() ? key : prefix + "." + key, fmt::format("expected a finite number, got {}", v.dump()));
    return v.get<double>();
  }
  std::string String(const json& obj, const std::string& prefix, const char* key) const {
    const json& v = Get(obj, prefix, key);
    if (!v.is_string()) Fail(prefix.empty() ? key : prefix + "." + key, fmt::format("expected a string, got {}", v.dump()));
    return v.get<std::string>();
  }
  FitSummary Summary(const json& obj, const std::string& field) const {
    FitSummary s;
    const json& iters = Get(obj, field, "iterations");
    const json& seqs = Get(obj, field, "sequences");
    if (!iters.is_number_integer() || !seqs.is_number_integer()) Fail(field, "iterations and sequences must be integers");
    s.iterations = iters.get<int>();
    s.sequences = seqs.get<int>();
    const json& conv = Get(obj, field, "converged");
    if (!conv.is_boolean()) Fail(field + ".converged", "expected true or false");
    s.converged = conv.get<bool>();
    const json& ll = Get(obj, field, "log_likelihood");
    s.log_likelihood = ll.is_number() ? ll.get<double>() : -std::numeric_limits<double>::infinity();
    return s;
  }
  // A probability vector of `states` entries in [0, 1] summing to 1 within 1e-8.
  Eigen::VectorXd Distribution(const json& obj, const std::string& field, const char* key, int states) const {
    const json& v = Get(obj, "window_start", key);
    if (!v.is_array() || static_cast<int>(v.size()) != states)
      Fail(field, fmt::format("expected a list of {} probabilities", states));
    Eigen::VectorXd p(states);
    for (int k = 0; k < states; ++k) {
      const json& x = v[static_cast<std::size_t>(k)];
      if (!x.is_number() || !(x.get<double>() >= 0.0 && x.get<double>() <= 1.0))
        Fail(fmt::format("{}[{}]", field, k), fmt::format("expected a probability in [0, 1], got {}", x.dump()));
      p[k] = x.get<double>();
    }
    if (std::abs(p.sum() - 1.0) > 1e-8) Fail(field, fmt::format("probabilities sum to {}, not 1", p.sum()));
    return p;
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

}  // namespace

void SaveIntentionModel(const IntentionModel& m, const std::filesystem::path& file) {
  const Provenance& p = m.provenance;
  json j = {
      {"format", kFormat},
      {"schema_version", kModelSchemaVersion},
      {"feature_set", std::string(ToString(m.feature_set))},
      {"window_s", m.window_s},
      {"threshold", m.threshold},
      {"other_hand_as_place_target", m.other_hand_as_place_target},
      {"pick", hmm::HmmToJson(m.pick)},
      {"place", hmm::HmmToJson(m.place)},
      {"provenance",
       {{"study", p.study},
        {"participants", p.participants},
        {"hands", p.hands},
        {"created", p.created},
        {"engine_version", p.engine_version},
        {"pick", SummaryToJson(p.pick)},
        {"place", SummaryToJson(p.place)}}}};
  // An empty window start means startprob; written out, so the file says so.
  const auto start_of = [](const Eigen::VectorXd& window_start, const hmm::GaussianHmm& hmm) {
    const Eigen::VectorXd& start = window_start.size() > 0 ? window_start : hmm.startprob();
    return std::vector<double>(start.begin(), start.end());
  };
  j["window_start"] = {{"pick", start_of(m.pick_window_start, m.pick)},
                       {"place", start_of(m.place_window_start, m.place)}};
  WriteFileAtomically(file, j.dump(1) + "\n");
}

IntentionModel LoadIntentionModel(const std::filesystem::path& file) {
  const json j = hmm::ReadJsonFile(file);
  const Reader r(file.string());
  if (r.String(j, "", "format") != kFormat)
    r.Fail("format", fmt::format("expected \"{}\" (is this an intention model file?)", kFormat));
  const json& version = r.Get(j, "", "schema_version");
  if (!version.is_number_integer() || version.get<int>() < 1 || version.get<int>() > kModelSchemaVersion)
    r.Fail("schema_version", fmt::format("unsupported model schema version {} (this build reads 1 to {})",
                                         version.dump(), kModelSchemaVersion));
  IntentionModel m;
  const std::string set = r.String(j, "", "feature_set");
  const auto parsed = ParseFeatureSet(set);
  if (!parsed) r.Fail("feature_set", fmt::format("unknown feature set '{}' (all, aoi+gs, tpa+gs, aoi+tpa)", set));
  m.feature_set = *parsed;
  m.window_s = r.Number(j, "", "window_s");
  if (!(m.window_s > 0)) r.Fail("window_s", fmt::format("must be positive, got {}", m.window_s));
  m.threshold = r.Number(j, "", "threshold");
  const json& other = r.Get(j, "", "other_hand_as_place_target");
  if (!other.is_boolean()) r.Fail("other_hand_as_place_target", "expected true or false");
  m.other_hand_as_place_target = other.get<bool>();
  m.pick = hmm::HmmFromJson(r.Get(j, "", "pick"), r.source(), "pick");
  m.place = hmm::HmmFromJson(r.Get(j, "", "place"), r.source(), "place");
  const int dims = static_cast<int>(Dims(m.feature_set).size());
  if (m.pick.n_features() != dims)
    r.Fail("pick.n_features", fmt::format("feature set '{}' needs {} features, the model has {}", set, dims,
                                          m.pick.n_features()));
  if (m.place.n_features() != dims)
    r.Fail("place.n_features", fmt::format("feature set '{}' needs {} features, the model has {}", set, dims,
                                           m.place.n_features()));
  if (version.get<int>() >= 2) {
    const json& ws = r.Get(j, "", "window_start");
    m.pick_window_start = r.Distribution(ws, "window_start.pick", "pick", m.pick.n_components());
    m.place_window_start = r.Distribution(ws, "window_start.place", "place", m.place.n_components());
  }
  const json& prov = r.Get(j, "", "provenance");
  Provenance& p = m.provenance;
  p.study = r.String(prov, "provenance", "study");
  const json& participants = r.Get(prov, "provenance", "participants");
  if (!participants.is_array()) r.Fail("provenance.participants", "expected a list of participant ids");
  for (const json& id : participants) {
    if (!id.is_string()) r.Fail("provenance.participants", "expected a list of participant ids");
    p.participants.push_back(id.get<std::string>());
  }
  p.hands = r.String(prov, "provenance", "hands");
  if (p.hands != "both" && p.hands != "left" && p.hands != "right")
    r.Fail("provenance.hands", fmt::format("expected both, left or right, got '{}'", p.hands));
  p.created = r.String(prov, "provenance", "created");
  p.engine_version = r.String(prov, "provenance", "engine_version");
  p.pick = r.Summary(r.Get(prov, "provenance", "pick"), "provenance.pick");
  p.place = r.Summary(r.Get(prov, "provenance", "place"), "provenance.place");
  return m;
}

}  // namespace intentscope::intent
