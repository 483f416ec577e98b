#include "engine/hmm/hmm_json.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/atomic_file.h"
#include "engine/common/input_error.h"
#include "engine/common/json_file.h"
#include "engine/hmm/hmm_internals.h"

namespace intentscope::hmm {
namespace {

using nlohmann::json;

std::string Join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

class Reader {
 public:
  Reader(const std::string& source, const std::string& path) : source_(source), path_(path) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& problem) const {
    throw InputError(source_, 0, 0, field, problem);
  }
  std::string Path(const std::string& key) const { return Join(path_, key); }

  const json& Field(const json& obj, const char* key) const {
    if (!obj.is_object()) Fail(path_, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) Fail(Path(key), "missing field");
    return *it;
  }

  // An integer in [1, max]; never wraps.
  int Count(const json& j, const std::string& field, int max) const {
    const std::optional<std::int64_t> v = JsonInteger(j);
    if (!v || *v < 1 || *v > max)
      Fail(field,
           fmt::format("expected an integer from 1 to {} (docs/HMM.md, \"Model JSON\"), got {}", max, QuoteJson(j)));
    return static_cast<int>(*v);
  }

  double Number(const json& j, const std::string& field) const {
    if (!j.is_number()) Fail(field, fmt::format("expected a number, got {}", QuoteJson(j)));
    const double v = j.get<double>();
    if (!std::isfinite(v)) Fail(field, "expected a finite number");
    return v;
  }

  // That `j` is nested arrays of the sizes `dims` (numbers not yet checked):
  // run before anything of that size is allocated.
  void Shape(const json& j, const std::string& field, std::initializer_list<int> dims) const {
    const int n = *dims.begin();
    const std::size_t left = dims.size();
    if (!j.is_array() || static_cast<int>(j.size()) != n) {
      const int* d = dims.begin();
      Fail(field, left == 1   ? fmt::format("expected an array of {} numbers", n)
                  : left == 2 ? fmt::format("expected {} rows of {} numbers", n, d[1])
                              : fmt::format("expected {} matrices of {}x{}", n, d[1], d[2]));
    }
    if (left == 1) return;
    for (int i = 0; i < n; ++i) {
      const std::string at = fmt::format("{}[{}]", field, i);
      if (left == 2)
        Shape(j[static_cast<std::size_t>(i)], at, {dims.begin()[1]});
      else
        Shape(j[static_cast<std::size_t>(i)], at, {dims.begin()[1], dims.begin()[2]});
    }
  }

  Eigen::VectorXd Vector(const json& j, const std::string& field, Eigen::Index n) const {
    if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != n)
      Fail(field, fmt::format("expected an array of {} numbers", n));
    Eigen::VectorXd v(n);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = Number(j[i], fmt::format("{}[{}]", field, i));
    return v;
  }

  Eigen::MatrixXd Matrix(const json& j, const std::string& field, Eigen::Index rows, Eigen::Index cols) const {
    if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != rows)
      Fail(field, fmt::format("expected {} rows of {} numbers", rows, cols));
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r) m.row(r) = Vector(j[r], fmt::format("{}[{}]", field, r), cols).transpose();
    return m;
  }

  // Runs a model setter; its std::invalid_argument becomes an InputError on `field`.
  template <typename F>
  void Validate(const std::string& field, F&& set) const {
    try {
      set();
    } catch (const std::invalid_argument& e) {
      Fail(field, e.what());
    }
  }

 private:
  std::string source_;
  std::string path_;
};

json ToJson(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

GaussianHmm HmmFromJson(const json& j, const std::string& source, const std::string& path) {
  Reader r(source, path);
  if (!j.is_object()) r.Fail(path, "expected a model object");
  if (auto it = j.find("schema_version"); it != j.end()) {
    if (JsonInteger(*it) != kHmmSchemaVersion)
      r.Fail(r.Path("schema_version"),
             fmt::format("unsupported HMM schema version {} (this build reads {})", QuoteJson(*it), kHmmSchemaVersion));
  }
  const int K = r.Count(r.Field(j, "n_components"), r.Path("n_components"), kMaxFileComponents);
  const int D = r.Count(r.Field(j, "n_features"), r.Path("n_features"), kMaxFileFeatures);
  const json& type_json = r.Field(j, "covariance_type");
  const std::string type = type_json.is_string() ? type_json.get<std::string>() : QuoteJson(type_json);
  if (type != "full" && type != "diag")
    r.Fail(r.Path("covariance_type"), fmt::format("expected \"full\" or \"diag\", got {}", Excerpt(type)));
  const bool full = type == "full";

  const std::string sp = r.Path("startprob"), tm = r.Path("transmat"), mu = r.Path("means"), cv = r.Path("covars");
  // Every array holds what K and D say before anything of their size is allocated.
  r.Shape(r.Field(j, "startprob"), sp, {K});
  r.Shape(r.Field(j, "transmat"), tm, {K, K});
  r.Shape(r.Field(j, "means"), mu, {K, D});
  if (full)
    r.Shape(r.Field(j, "covars"), cv, {K, D, D});
  else
    r.Shape(r.Field(j, "covars"), cv, {K, D});

  const Eigen::VectorXd startprob = r.Vector(r.Field(j, "startprob"), sp, K);
  r.Validate(sp, [&] { internal::CheckProbabilities(startprob, "startprob"); });
  const Eigen::MatrixXd transmat = r.Matrix(r.Field(j, "transmat"), tm, K, K);
  for (int i = 0; i < K; ++i) {
    const std::string row = fmt::format("{}[{}]", tm, i);
    r.Validate(row, [&] { internal::CheckProbabilities(transmat.row(i).transpose(), fmt::format("transmat[{}]", i)); });
  }
  const Eigen::MatrixXd means = r.Matrix(r.Field(j, "means"), mu, K, D);
  for (int k = 0; k < K; ++k)
    for (int i = 0; i < D; ++i)
      if (!(std::abs(means(k, i)) <= kMaxFileMean))
        r.Fail(fmt::format("{}[{}][{}]", mu, k, i),
               fmt::format("mean {} is beyond ±{:g} (docs/HMM.md, \"Model JSON\")", means(k, i), kMaxFileMean));
  std::vector<Eigen::MatrixXd> c(K);
  const json& covars = r.Field(j, "covars");
  for (int k = 0; k < K; ++k) {
    const std::string field = fmt::format("{}[{}]", cv, k);
    if (full) {
      c[k] = r.Matrix(covars[static_cast<std::size_t>(k)], field, D, D);
    } else {
      c[k] = r.Vector(covars[static_cast<std::size_t>(k)], field, D).asDiagonal();
      for (int i = 0; i < D; ++i)
        if (!(c[k](i, i) > 0.0))
          r.Fail(fmt::format("{}[{}]", field, i), fmt::format("expected a positive variance, got {}", c[k](i, i)));
    }
    r.Validate(field, [&] { internal::CheckCovariance(c[k], D, fmt::format("covars[{}]", k)); });
    // Numerically degenerate: what no fit produces and no window can be scored with.
    for (int i = 0; i < D; ++i)
      if (!(c[k](i, i) >= kMinFileVariance && c[k](i, i) <= kMaxFileVariance))
        r.Fail(field, fmt::format("variance {} of feature {} is outside {:g} … {:g} (docs/HMM.md, \"Model JSON\")",
                                  c[k](i, i), i, kMinFileVariance, kMaxFileVariance));
    Eigen::MatrixXd L;
    if (!internal::Factor(c[k], L))
      r.Fail(field,
             "numerically singular covariance (a Cholesky pivot L_ii² below 1e-12·Σ_ii: a feature is a "
             "linear combination of the others)");
  }

  GaussianHmm model(K, D, full ? CovarianceType::kFull : CovarianceType::kDiag);
  r.Validate(sp, [&] { model.SetStartprob(startprob); });
  r.Validate(tm, [&] { model.SetTransmat(transmat); });
  r.Validate(mu, [&] { model.SetMeans(means); });
  r.Validate(cv, [&] { model.SetCovars(c); });
  return model;
}

json HmmToJson(const GaussianHmm& model) {
  const bool full = model.covariance_type() == CovarianceType::kFull;
  json covars = json::array();
  if (full) {
    for (const Eigen::MatrixXd& c : model.covars()) covars.push_back(ToJson(c));
  } else {
    covars = ToJson(model.DiagonalCovars());
  }
  json startprob = json::array();
  for (Eigen::Index k = 0; k < model.startprob().size(); ++k) startprob.push_back(model.startprob()[k]);
  return {{"schema_version", kHmmSchemaVersion},
          {"n_components", model.n_components()},
          {"n_features", model.n_features()},
          {"covariance_type", full ? "full" : "diag"},
          {"startprob", startprob},
          {"transmat", ToJson(model.transmat())},
          {"means", ToJson(model.means())},
          {"covars", covars}};
}

GaussianHmm LoadHmm(const std::filesystem::path& file) { return HmmFromJson(ReadJsonFile(file), file.string()); }

void SaveHmm(const std::filesystem::path& file, const GaussianHmm& model) {
  WriteFileAtomically(file, HmmToJson(model).dump(2) + "\n");
}

std::vector<Eigen::MatrixXd> SequencesFromJson(const json& j, const std::string& source) {
  Reader r(source, "");
  const json& seqs = r.Field(j, "sequences");
  if (!seqs.is_array()) r.Fail("sequences", "expected an array of sequences");
  std::vector<Eigen::MatrixXd> out;
  out.reserve(seqs.size());
  Eigen::Index D = -1;
  for (std::size_t s = 0; s < seqs.size(); ++s) {
    const std::string field = fmt::format("sequences[{}]", s);
    const json& seq = seqs[s];
    if (!seq.is_array() || seq.empty()) r.Fail(field, "expected a non-empty array of samples");
    if (D < 0) {
      if (!seq[0].is_array() || seq[0].empty()) r.Fail(field + "[0]", "expected an array of feature values");
      D = static_cast<Eigen::Index>(seq[0].size());
    }
    out.push_back(r.Matrix(seq, field, static_cast<Eigen::Index>(seq.size()), D));
  }
  if (out.empty()) r.Fail("sequences", "expected at least one sequence");
  return out;
}

std::vector<Eigen::MatrixXd> LoadSequences(const std::filesystem::path& file) {
  return SequencesFromJson(ReadJsonFile(file), file.string());
}

}  // namespace intentscope::hmm
