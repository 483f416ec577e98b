#include "engine/features/feature_extractor.h"

#include <cmath>
#include <limits>
#include <span>

namespace intentscope::features {

double ActingSwitchTime(const study::Trial& trial, const study::Labels* labels) {
  const Hand picking = study::PickingHand(trial.info.block);
  auto pick_end = [&](const study::Labels& segments) -> std::optional<double> {
    for (const study::Segment& s : segments) {
      if (s.trial == trial.info.id && s.phase == study::Phase::kPick && s.hand == picking) {
        return s.end;
      }
    }
    return std::nullopt;
  };
  if (labels != nullptr) {
    if (auto end = pick_end(*labels)) return *end;
  }
  if (auto end = pick_end(study::DefaultLabels(trial))) return *end;
  return std::numeric_limits<double>::infinity();
}

FeatureExtractor::FeatureExtractor(const scene::Scene& scene, double frame_rate, const FeatureOptions& options)
    : options_(options), frame_(scene, frame_rate, options) {}

namespace {

FeatureTable EmptyTable(const study::Trial& trial, HandChoice choice, const FeatureColumns& columns) {
  FeatureTable table;
  table.trial = trial.info.id;
  table.choice = choice;
  table.columns = columns.names();
  table.values = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(trial.FrameCount()), columns.size());
  table.hand.resize(trial.FrameCount());
  return table;
}

}  // namespace

FeatureTable FeatureExtractor::Compute(const study::Trial& trial, HandChoice choice, const study::Labels* labels) {
  CheckStreams(trial);
  FeatureTable table = EmptyTable(trial, choice, frame_.columns());
  const double switch_time = choice == HandChoice::kActing ? ActingSwitchTime(trial, labels) : 0.0;
  const Hand picking = study::PickingHand(trial.info.block);
  const Hand placing = study::PlacingHand(trial.info.block);
  // Hands whose TPA rows are needed; the other's extractor is not run.
  std::array<bool, 2> needed = {choice != HandChoice::kRight, choice != HandChoice::kLeft};
  if (choice == HandChoice::kActing) {
    needed = {false, false};
    needed[Index(picking)] = needed[Index(placing)] = true;
  }
  frame_.Reset(trial.object_ids, needed);
  for (std::size_t f = 0; f < trial.FrameCount(); ++f) {
    Hand hand = choice == HandChoice::kLeft ? Hand::kLeft : Hand::kRight;
    if (choice == HandChoice::kActing) hand = trial.time[f] < switch_time ? picking : placing;
    table.hand[f] = hand;
    frame_.Update(InputAt(trial, f));
    table.values.row(static_cast<Eigen::Index>(f)) = frame_.row(hand);
  }
  return table;
}

std::array<FeatureTable, 2> FeatureExtractor::ComputeBothHands(const study::Trial& trial,
                                                               std::array<bool, 2> tpa_hands) {
  CheckStreams(trial);
  std::array<FeatureTable, 2> tables = {EmptyTable(trial, HandChoice::kLeft, frame_.columns()),
                                        EmptyTable(trial, HandChoice::kRight, frame_.columns())};
  frame_.Reset(trial.object_ids, tpa_hands);
  for (std::size_t f = 0; f < trial.FrameCount(); ++f) {
    frame_.Update(InputAt(trial, f));
    for (Hand h : kBothHands) {
      tables[Index(h)].hand[f] = h;
      tables[Index(h)].values.row(static_cast<Eigen::Index>(f)) = frame_.row(h);
    }
  }
  return tables;
}

}  // namespace intentscope::features
