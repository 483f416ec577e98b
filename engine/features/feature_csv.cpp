#include "engine/features/feature_csv.h"

#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/common/atomic_file.h"

namespace intentscope::features {

std::string FeatureCsv(const std::vector<FeatureTable>& tables) {
  std::string out;
  const std::vector<std::string>* columns = tables.empty() ? nullptr : &tables.front().columns;
  out += "trial,time,hand";
  if (columns != nullptr) {
    for (std::size_t c = FeatureColumns::kGsColumn; c < columns->size(); ++c) {
      out += ',';
      out += (*columns)[c];
    }
  } else {
    out += ",gs";
  }
  out += '\n';
  auto it = std::back_inserter(out);
  for (const FeatureTable& table : tables) {
    if (table.columns != *columns) {
      throw std::invalid_argument("feature tables of trial '" + table.trial +
                                  "' have other columns than those of trial '" + tables.front().trial + "'");
    }
    for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
      fmt::format_to(it, "{},{:.6f},{},{:g}", table.trial, table.values(r, FeatureColumns::kTimeColumn),
                     ToString(table.hand[static_cast<std::size_t>(r)]), table.values(r, FeatureColumns::kGsColumn));
      for (Eigen::Index c = FeatureColumns::kGsColumn + 1; c < table.values.cols(); ++c) {
        fmt::format_to(it, ",{:.6g}", table.values(r, c));
      }
      out += '\n';
    }
  }
  return out;
}

void WriteFeatureCsv(const std::vector<FeatureTable>& tables, const std::filesystem::path& path) {
  WriteFileAtomically(path, FeatureCsv(tables));
}

}  // namespace intentscope::features
