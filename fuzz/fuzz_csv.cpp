// The CSV cell reader: one input parsed as each of the four stream kinds a
// study holds (study_load.cpp's LoadTrialStreams: gaze with its validity
// column, head, hands, and objects with the layout its header selects).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/study/csv_cells.h"
#include "engine/study/study_files.h"
#include "fuzz/fuzz_support.h"

using namespace intentscope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<study::ColumnSpec> gaze = study::detail::GazeLayout();
  static const std::vector<study::ColumnSpec> head = study::detail::HeadLayout();
  static const std::vector<study::ColumnSpec> hands = study::detail::HandsLayout();
  const std::string_view text = fuzz::AsText(data, size);
  study::CsvTable table;
  fuzz::AcceptOrReject([&] { study::ParseCsv("gaze.csv", text, gaze, /*validity_column=*/1, table); });
  fuzz::AcceptOrReject([&] { study::ParseCsv("head.csv", text, head, -1, table); });
  fuzz::AcceptOrReject([&] { study::ParseCsv("hands.csv", text, hands, -1, table); });
  fuzz::AcceptOrReject([&] {
    const std::string file = "objects.csv";
    std::vector<std::string> object_ids;
    const std::vector<study::ColumnSpec> objects =
        study::detail::ObjectsLayout(study::ReadCsvHeader(file, text).names, fuzz::DemoScene(), file, object_ids);
    study::CsvTable objects_table;
    study::ParseCsv(file, text, objects, -1, objects_table);
  });
  return 0;
}
