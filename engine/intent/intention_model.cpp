#include "engine/intent/intention_model.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/atomic_file.h"
#include "engine/common/input_error.h"
#include "engine/common/json_file.h"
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
      Fail(prefix.empty() ? key : prefix + "." + key, fmt::format("expected a finite number, got {}", QuoteJson(v)));
    return v.get<double>();
  }
  std::string String(const json& obj, const std::string& prefix, const char* key) const {
    const json& v = Get(obj, prefix, key);
    if (!v.is_string())
      Fail(prefix.empty() ? key : prefix + "." + key, fmt::format("expected a string, got {}", QuoteJson(v)));
    return v.get<std::string>();
  }
  FitSummary Summary(const json& obj, const std::string& field) const {
    FitSummary s;
    const std::optional<std::int64_t> iters = JsonInteger(Get(obj, field, "iterations"));
    const std::optional<std::int64_t> seqs = JsonInteger(Get(obj, field, "sequences"));
    constexpr std::int64_t kMax = std::numeric_limits<int>::max();
    if (!iters || !seqs || *iters < 0 || *seqs < 0 || *iters > kMax || *seqs > kMax)
      Fail(field, "iterations and sequences must be integers from 0 to 2147483647");
    s.iterations = static_cast<int>(*iters);
    s.sequences = static_cast<int>(*seqs);
    const json& conv = Get(obj, field, "converged");
    if (!conv.is_boolean()) Fail(field + ".converged", "expected true or false");
    s.converged = conv.get<bool>();
    const json& ll = Get(obj, field, "log_likelihood");
    s.log_likelihood = ll.is_number() ? ll.get<double>() : -std::numeric_limits<double>::infinity();
    return s;
  }
  // A probability vector of `states` entries in [0, 1] summing to 1 within 1e-8.
  Eigen::VectorXd Distribution(const json& obj, const std::string& prefix, const char* key, int states) const {
    const std::string field = prefix + "." + key;
    const json& v = Get(obj, prefix, key);
    if (!v.is_array() || static_cast<int>(v.size()) != states)
      Fail(field, fmt::format("expected a list of {} probabilities", states));
    Eigen::VectorXd p(states);
    for (int k = 0; k < states; ++k) {
      const json& x = v[static_cast<std::size_t>(k)];
      if (!x.is_number() || !(x.get<double>() >= 0.0 && x.get<double>() <= 1.0))
        Fail(fmt::format("{}[{}]", field, k), fmt::format("expected a probability in [0, 1], got {}", QuoteJson(x)));
      p[k] = x.get<double>();
    }
    if (std::abs(p.sum() - 1.0) > 1e-8) Fail(field, fmt::format("probabilities sum to {}, not 1", p.sum()));
    return p;
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

std::vector<double> ToVector(const Eigen::VectorXd& v) { return std::vector<double>(v.begin(), v.end()); }

// An empty window start means startprob; written out, so the file says so.
json WindowStartJson(const Eigen::VectorXd& pick_start, const hmm::GaussianHmm& pick,
                     const Eigen::VectorXd& place_start, const hmm::GaussianHmm& place) {
  return {{"pick", ToVector(pick_start.size() > 0 ? pick_start : pick.startprob())},
          {"place", ToVector(place_start.size() > 0 ? place_start : place.startprob())}};
}

// Reads a pick/place HMM pair at `prefix` ("" or "background") and checks
// that both have the feature set's dimension.
std::pair<hmm::GaussianHmm, hmm::GaussianHmm> ReadPair(const Reader& r, const json& obj, const std::string& prefix,
                                                       FeatureSet set) {
  const auto field = [&](const char* key) { return prefix.empty() ? std::string(key) : prefix + "." + key; };
  hmm::GaussianHmm pick = hmm::HmmFromJson(r.Get(obj, prefix, "pick"), r.source(), field("pick"));
  hmm::GaussianHmm place = hmm::HmmFromJson(r.Get(obj, prefix, "place"), r.source(), field("place"));
  const int dims = static_cast<int>(Dims(set).size());
  for (const auto& [name, model] : {std::pair{"pick", &pick}, std::pair{"place", &place}}) {
    if (model->n_features() != dims)
      r.Fail(field(name) + ".n_features", fmt::format("feature set '{}' needs {} features, the model has {}",
                                                      ToString(set), dims, model->n_features()));
  }
  return {std::move(pick), std::move(place)};
}

}  // namespace

std::string_view ToString(Scoring scoring) {
  return scoring == Scoring::kLikelihood ? "likelihood" : "likelihood-ratio";
}

std::optional<Scoring> ParseScoring(std::string_view text) {
  if (text == "likelihood") return Scoring::kLikelihood;
  if (text == "likelihood-ratio") return Scoring::kLikelihoodRatio;
  return std::nullopt;
}

double DecisionThreshold(const IntentionModel& model) {
  return model.scoring == Scoring::kLikelihoodRatio ? 0.0 : model.threshold;
}

IntentionModel WithoutBackground(IntentionModel model) {
  model.scoring = Scoring::kLikelihood;
  model.background.reset();
  return model;
}

void SaveIntentionModel(const IntentionModel& m, const std::filesystem::path& file) {
  const Provenance& p = m.provenance;
  json j = {{"format", kFormat},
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
  const study::LabelsProvenance& labels = p.labels;
  if (!labels.version.empty() || !labels.file.empty())  // else unknown, as in files from before label versions
    j["provenance"]["labels"] = {{"version", labels.version}, {"file", labels.file}, {"sha256", labels.sha256}};
  if (labels.unsaved) j["provenance"]["labels"]["unsaved"] = true;
  j["window_start"] = WindowStartJson(m.pick_window_start, m.pick, m.place_window_start, m.place);
  j["scoring"] = std::string(ToString(m.scoring));
  j["aoi_shapes"] = std::string(gaze::ToString(m.aoi_shapes));
  if (m.scoring == Scoring::kLikelihoodRatio) {
    if (!m.background) throw std::invalid_argument("a likelihood-ratio model needs its background models");
    const BackgroundModels& b = *m.background;
    j["background"] = {{"pick", hmm::HmmToJson(b.pick)},
                       {"place", hmm::HmmToJson(b.place)},
                       {"window_start", WindowStartJson(b.pick_window_start, b.pick, b.place_window_start, b.place)}};
    j["provenance"]["background"] = {{"pick", SummaryToJson(p.background_pick)},
                                     {"place", SummaryToJson(p.background_place)}};
  }
  WriteFileAtomically(file, j.dump(1) + "\n");
}

IntentionModel LoadIntentionModel(const std::filesystem::path& file) {
  return IntentionModelFromJson(ReadJsonFile(file), file.string());
}

IntentionModel IntentionModelFromJson(const nlohmann::json& j, const std::string& source) {
  const Reader r(source);
  if (r.String(j, "", "format") != kFormat)
    r.Fail("format", fmt::format("expected \"{}\" (is this an intention model file?)", kFormat));
  const json& version_json = r.Get(j, "", "schema_version");
  const std::optional<std::int64_t> version = JsonInteger(version_json);
  if (!version || *version < 1 || *version > kModelSchemaVersion)
    r.Fail("schema_version", fmt::format("unsupported model schema version {} (this build reads 1 to {})",
                                         QuoteJson(version_json), kModelSchemaVersion));
  IntentionModel m;
  const std::string set = r.String(j, "", "feature_set");
  const auto parsed = ParseFeatureSet(set);
  if (!parsed)
    r.Fail("feature_set", fmt::format("unknown feature set '{}' (all, aoi+gs, tpa+gs, aoi+tpa)", Excerpt(set)));
  m.feature_set = *parsed;
  m.window_s = r.Number(j, "", "window_s");
  if (!(m.window_s > 0 && m.window_s <= kMaxWindowSeconds))
    r.Fail("window_s",
           fmt::format("expected a positive window of at most {:g} s, got {}", kMaxWindowSeconds, m.window_s));
  m.threshold = r.Number(j, "", "threshold");
  if (!(std::abs(m.threshold) <= kMaxAbsThreshold))
    r.Fail("threshold", fmt::format("expected a log-likelihood threshold from {:g} to {:g}, got {}", -kMaxAbsThreshold,
                                    kMaxAbsThreshold, m.threshold));
  const json& other = r.Get(j, "", "other_hand_as_place_target");
  if (!other.is_boolean()) r.Fail("other_hand_as_place_target", "expected true or false");
  m.other_hand_as_place_target = other.get<bool>();
  std::tie(m.pick, m.place) = ReadPair(r, j, "", m.feature_set);
  if (*version >= 2) {
    const json& ws = r.Get(j, "", "window_start");
    m.pick_window_start = r.Distribution(ws, "window_start", "pick", m.pick.n_components());
    m.place_window_start = r.Distribution(ws, "window_start", "place", m.place.n_components());
  }
  if (*version >= 3) {
    const std::string scoring = r.String(j, "", "scoring");
    const auto parsed_scoring = ParseScoring(scoring);
    if (!parsed_scoring)
      r.Fail("scoring", fmt::format("expected likelihood or likelihood-ratio, got '{}'", Excerpt(scoring)));
    m.scoring = *parsed_scoring;
  }
  if (*version >= 4) {
    const std::string shapes = r.String(j, "", "aoi_shapes");
    const auto parsed_shapes = gaze::ParseAoiShapes(shapes);
    if (!parsed_shapes) r.Fail("aoi_shapes", fmt::format("expected boxes or exact, got '{}'", Excerpt(shapes)));
    m.aoi_shapes = *parsed_shapes;
  }
  if (m.scoring == Scoring::kLikelihoodRatio) {
    const json& bg = r.Get(j, "", "background");
    BackgroundModels b;
    std::tie(b.pick, b.place) = ReadPair(r, bg, "background", m.feature_set);
    const json& ws = r.Get(bg, "background", "window_start");
    b.pick_window_start = r.Distribution(ws, "background.window_start", "pick", b.pick.n_components());
    b.place_window_start = r.Distribution(ws, "background.window_start", "place", b.place.n_components());
    m.background = std::move(b);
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
    r.Fail("provenance.hands", fmt::format("expected both, left or right, got '{}'", Excerpt(p.hands)));
  p.created = r.String(prov, "provenance", "created");
  p.engine_version = r.String(prov, "provenance", "engine_version");
  p.pick = r.Summary(r.Get(prov, "provenance", "pick"), "provenance.pick");
  p.place = r.Summary(r.Get(prov, "provenance", "place"), "provenance.place");
  if (prov.contains("labels")) {  // optional: models trained before label versions have none
    const json& labels = r.Get(prov, "provenance", "labels");
    p.labels.version = r.String(labels, "provenance.labels", "version");
    p.labels.file = r.String(labels, "provenance.labels", "file");
    p.labels.sha256 = r.String(labels, "provenance.labels", "sha256");
    if (labels.contains("unsaved")) {
      if (!labels["unsaved"].is_boolean()) r.Fail("provenance.labels.unsaved", "expected true or false");
      p.labels.unsaved = labels["unsaved"].get<bool>();
    }
  }
  if (m.scoring == Scoring::kLikelihoodRatio) {
    const json& bg = r.Get(prov, "provenance", "background");
    p.background_pick = r.Summary(r.Get(bg, "provenance.background", "pick"), "provenance.background.pick");
    p.background_place = r.Summary(r.Get(bg, "provenance.background", "place"), "provenance.background.place");
  }
  return m;
}

}  // namespace intentscope::intent
