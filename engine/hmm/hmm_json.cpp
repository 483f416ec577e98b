#include "engine/hmm/hmm_json.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/atomic_file.h"
#include "engine/common/input_error.h"

namespace intentscope::hmm {
namespace {

using nlohmann::json;

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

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

  int PositiveInt(const json& j, const std::string& field) const {
    if (!j.is_number_integer() || j.get<long long>() < 1 || j.get<long long>() > 1'000'000)
      Fail(field, fmt::format("expected a positive integer, got {}", j.dump()));
    return j.get<int>();
  }

  double Number(const json& j, const std::string& field) const {
    if (!j.is_number()) Fail(field, fmt::format("expected a number, got {}", j.dump()));
    const double v = j.get<double>();
    if (!std::isfinite(v)) Fail(field, "expected a finite number");
    return v;
  }

  Eigen::VectorXd Vector(const json& j, const std::string& field, Eigen::Index n) const {
    if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != n)
      Fail(field, fmt::format("expected an array of {} numbers", n));
    Eigen::VectorXd v(n);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = Number(j[i], fmt::format("{}[{}]", field, i));
    return v;
  }

  Eigen::MatrixXd Matrix(const json& j, const std::string& field, Eigen::Index rows,
                         Eigen::Index cols) const {
    if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != rows)
      Fail(field, fmt::format("expected {} rows of {} numbers", rows, cols));
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r)
      m.row(r) = Vector(j[r], fmt::format("{}[{}]", field, r), cols).transpose();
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
    if (!it->is_number_integer() || it->get<long long>() != kHmmSchemaVersion)
      r.Fail(r.Path("schema_version"),
             fmt::format("unsupported HMM schema version {} (this build reads {})", it->dump(),
                         kHmmSchemaVersion));
  }
  const int K = r.PositiveInt(r.Field(j, "n_components"), r.Path("n_components"));
  const int D = r.PositiveInt(r.Field(j, "n_features"), r.Path("n_features"));
  const json& type_json = r.Field(j, "covariance_type");
  const std::string type = type_json.is_string() ? type_json.get<std::string>() : type_json.dump();
  if (type != "full" && type != "diag")
    r.Fail(r.Path("covariance_type"), fmt::format("expected \"full\" or \"diag\", got {}", type));
  GaussianHmm model(K, D, type == "full" ? CovarianceType::kFull : CovarianceType::kDiag);

  const std::string sp = r.Path("startprob"), tm = r.Path("transmat"), mu = r.Path("means"),
                    cv = r.Path("covars");
  const Eigen::VectorXd startprob = r.Vector(r.Field(j, "startprob"), sp, K);
  r.Validate(sp, [&] { model.SetStartprob(startprob); });
  const Eigen::MatrixXd transmat = r.Matrix(r.Field(j, "transmat"), tm, K, K);
  for (int i = 0; i < K; ++i) {
    const std::string row = fmt::format("{}[{}]", tm, i);
    r.Validate(row, [&] {
      Eigen::MatrixXd probe = Eigen::MatrixXd::Identity(K, K);
      probe.row(i) = transmat.row(i);
      model.SetTransmat(probe);
    });
  }
  r.Validate(tm, [&] { model.SetTransmat(transmat); });
  const Eigen::MatrixXd means = r.Matrix(r.Field(j, "means"), mu, K, D);
  r.Validate(mu, [&] { model.SetMeans(means); });
  const json& covars = r.Field(j, "covars");
  if (!covars.is_array() || static_cast<int>(covars.size()) != K)
    r.Fail(cv, type == "full" ? fmt::format("expected {} matrices of {}x{}", K, D, D)
                              : fmt::format("expected {} rows of {} variances", K, D));
  if (type == "full") {
    std::vector<Eigen::MatrixXd> c(K);
    for (int k = 0; k < K; ++k) {
      const std::string field = fmt::format("{}[{}]", cv, k);
      c[k] = r.Matrix(covars[k], field, D, D);
      r.Validate(field, [&] {
        std::vector<Eigen::MatrixXd> probe(K, Eigen::MatrixXd::Identity(D, D));
        probe[k] = c[k];
        model.SetCovars(probe);
      });
    }
    r.Validate(cv, [&] { model.SetCovars(c); });
  } else {
    const Eigen::MatrixXd v = r.Matrix(covars, cv, K, D);
    for (int k = 0; k < K; ++k)
      for (int i = 0; i < D; ++i)
        if (!(v(k, i) > 0.0))
          r.Fail(fmt::format("{}[{}][{}]", cv, k, i),
                 fmt::format("expected a positive variance, got {}", v(k, i)));
    r.Validate(cv, [&] { model.SetDiagCovars(v); });
  }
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

json ReadJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), 0, 0, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(file.string(), line, column, "", fmt::format("invalid JSON: {}", e.what()));
  }
}

GaussianHmm LoadHmm(const std::filesystem::path& file) {
  return HmmFromJson(ReadJsonFile(file), file.string());
}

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
    if (!seq.is_array() || seq.empty())
      r.Fail(field, "expected a non-empty array of samples");
    if (D < 0) {
      if (!seq[0].is_array() || seq[0].empty())
        r.Fail(field + "[0]", "expected an array of feature values");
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
