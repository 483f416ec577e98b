#pragma once

// GaussianHmm <-> JSON (docs/HMM.md, "Model JSON"), with hmmlearn's names and
// shapes so a model can be embedded in a bigger file (the classifier's):
//   {"schema_version": 1, "n_components": K, "n_features": D,
//    "covariance_type": "full" | "diag",
//    "startprob": [K], "transmat": [K][K] (row = from-state),
//    "means": [K][D], "covars": [K][D][D] (full) or [K][D] variances (diag)}
// "schema_version" is written always and optional on reading (a plain
// hmmlearn dump has none); any other value than 1 is refused.
//
// Sequences (the CLI's data files): {"sequences": [[[x_0..x_{D-1}], ...], ...]},
// each sequence a list of samples, row = sample.
//
// All loaders throw intentscope::InputError naming the source, the JSON path
// of the offending field (e.g. "transmat[2]", "covars[1]") and what was
// expected; line and column for JSON syntax errors. Files are read with
// intentscope::ReadJsonFile (engine/common/json_file.h: size and nesting
// limits). Nothing half-loaded is ever returned.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "engine/hmm/gaussian_hmm.h"

namespace intentscope::hmm {

inline constexpr int kHmmSchemaVersion = 1;

/// Limits of a model read from a file (docs/HMM.md, "Model JSON"). The
/// counts are checked, and every array's shape against them, before
/// anything of their size is allocated; the value limits reject numerically
/// degenerate models (whose densities overflow for ordinary data, and whose
/// scores no decision can use) at load instead of at scoring.
inline constexpr int kMaxFileComponents = 64;  ///< n_components
inline constexpr int kMaxFileFeatures = 64;    ///< n_features (also the classifier's per-frame limit)
inline constexpr double kMinFileVariance = 1e-12;
inline constexpr double kMaxFileVariance = 1e12;
inline constexpr double kMaxFileMean = 1e12;  ///< |μ|

/// `source` names the file, `path` the JSON path of `json` inside it ("" at
/// the top level), both for error messages. Validates the limits above,
/// shapes, stochastic rows (within 1e-8), symmetric positive-definite
/// covariances that are numerically non-singular (every Cholesky pivot
/// L_ii² ≥ 1e-12·Σ_ii, the rule Fit keeps) with variances within the limits.
GaussianHmm HmmFromJson(const nlohmann::json& json, const std::string& source, const std::string& path = "");
nlohmann::json HmmToJson(const GaussianHmm& model);

GaussianHmm LoadHmm(const std::filesystem::path& file);
/// Written with WriteFileAtomically; throws std::runtime_error on I/O failure.
void SaveHmm(const std::filesystem::path& file, const GaussianHmm& model);

/// Each sequence as a (T_i × D) matrix; every sample must have the same
/// number of finite features, every sequence at least one sample.
std::vector<Eigen::MatrixXd> SequencesFromJson(const nlohmann::json& json, const std::string& source);
std::vector<Eigen::MatrixXd> LoadSequences(const std::filesystem::path& file);

}  // namespace intentscope::hmm
