#pragma once

// Feature tables as CSV (docs/FORMAT.md, "Feature CSV"): a header
//   trial,time,hand,gs,aoi_<id>…,tpa_<id>…
// then one row per frame of every table, in the order given: the trial id,
// time (s, 6 decimals), the row's hand ("left"/"right"), gs (0/1) and every
// AOI/TPA value (at most 6 significant digits). Readable by pandas.read_csv.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/features/feature_table.h"

namespace intentscope::features {

/// Throws std::invalid_argument when the tables' column sets differ.
std::string FeatureCsv(const std::vector<FeatureTable>& tables);

/// Writes FeatureCsv(tables) to `path` with WriteFileAtomically (throws
/// std::runtime_error on I/O failure).
void WriteFeatureCsv(const std::vector<FeatureTable>& tables, const std::filesystem::path& path);

}  // namespace intentscope::features
