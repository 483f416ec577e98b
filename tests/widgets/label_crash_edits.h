#pragma once

// The edits the crash-recovery test makes (tests/widgets/label_store_test.cpp):
// once in the child process that is then killed, once in the test to know
// what the recovered labels must be. Written for the test study
// (test_study.h): a moved boundary, a retargeted pick and a deleted place.

#include <optional>
#include <vector>

#include <QString>

#include "engine/study/study.h"
#include "widgets/labeling/label_document.h"

namespace intentscope::testing {

/// Applies the three edits through LabelDocument::edit; the first refused
/// edit's message, or nothing.
inline std::optional<QString> ApplyCrashEdits(widgets::LabelDocument& doc) {
  // P01-right-00: the pick ends, and the place starts, at 0.9 s instead of 1.0 s.
  std::vector<study::Segment> first = doc.trialSegments("P01-right-00");
  for (study::Segment& s : first) (s.phase == study::Phase::kPick ? s.end : s.start) = 0.9;
  if (auto error = doc.edit("P01-right-00", first, "Move boundary")) return error;

  // P01-right-01: the pick goes to another cylinder of the scene.
  std::vector<study::Segment> second = doc.trialSegments("P01-right-01");
  const scene::Scene& scene = doc.study()->scene;
  for (study::Segment& s : second) {
    if (s.phase != study::Phase::kPick) continue;
    for (std::size_t i : scene.pickables())
      if (scene.object(i).id != s.target) {
        s.target = scene.object(i).id;
        break;
      }
  }
  if (auto error = doc.edit("P01-right-01", second, "Relabel target")) return error;

  // P01-left-01: the place segment is deleted.
  std::vector<study::Segment> third = doc.trialSegments("P01-left-01");
  std::erase_if(third, [](const study::Segment& s) { return s.phase == study::Phase::kPlace; });
  return doc.edit("P01-left-01", third, "Delete segment");
}

}  // namespace intentscope::testing
