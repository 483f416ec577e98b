#include "engine/importers/aligned_streams.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/study/csv_cells.h"
#include "engine/study/stream_alignment.h"
#include "engine/study/study_files.h"

namespace intentscope::importers::detail {
namespace {

// A table in the canonical column order of a study stream, as
// study::detail::Align* read it. Its file columns are unknown (0): the
// aligners only name them in errors, which the preconditions rule out.
struct Table {
  std::vector<study::ColumnSpec> layout;
  study::CsvTable csv;
  std::size_t stride;

  Table(std::vector<study::ColumnSpec> columns, std::size_t rows) : layout(std::move(columns)) {
    stride = layout.size();
    csv.file = "<import>";
    csv.columns = &layout;
    csv.file_columns.assign(stride, 0);
    csv.rows = rows;
    csv.values.assign(rows * stride, 0.0);
  }
  double* Row(std::size_t r) { return &csv.values[r * stride]; }
};

void PutPose(double* p, const scene::Pose& pose) {
  for (int k = 0; k < 3; ++k) p[k] = pose.position[k];
  p[3] = pose.orientation.w();
  p[4] = pose.orientation.x();
  p[5] = pose.orientation.y();
  p[6] = pose.orientation.z();
}

}  // namespace

std::vector<double> FrameTimes(double start, double end, double rate) {
  const double span = std::max(0.0, end - start);
  const auto frames = static_cast<std::size_t>(std::floor(span * rate + 1e-6)) + 1;
  std::vector<double> t(frames);
  for (std::size_t i = 0; i < frames; ++i) t[i] = start + static_cast<double>(i) / rate;
  return t;
}

void AlignGaze(const GazeSamples& gaze, study::Trial& trial) {
  trial.gaze.clear();
  if (gaze.t.empty()) {
    trial.gaze.assign(trial.FrameCount(), study::GazeSample{});
    return;
  }
  Table table(study::detail::GazeLayout(), gaze.t.size());
  for (std::size_t r = 0; r < gaze.t.size(); ++r) {
    double* p = table.Row(r);
    p[0] = gaze.t[r];
    p[1] = gaze.valid[r];
    for (int k = 0; k < 3; ++k) {
      p[2 + k] = gaze.origin[r][k];
      p[5 + k] = gaze.valid[r] ? gaze.direction[r][k] : std::numeric_limits<double>::quiet_NaN();
    }
  }
  trial.gaze.reserve(trial.FrameCount());
  study::detail::AlignGaze(table.csv, trial);
}

void AlignHead(const PoseSamples& head, study::Trial& trial) {
  trial.head.clear();
  if (head.t.empty()) {
    trial.head.assign(trial.FrameCount(), scene::Pose{});
    return;
  }
  Table table(study::detail::HeadLayout(), head.t.size());
  for (std::size_t r = 0; r < head.t.size(); ++r) {
    table.Row(r)[0] = head.t[r];
    PutPose(table.Row(r) + 1, head.pose[r]);
  }
  trial.head.reserve(trial.FrameCount());
  study::detail::AlignHead(table.csv, trial);
}

void AlignHand(const HandSamples& hand, Hand which, study::Trial& trial) {
  std::vector<study::HandSample>& out = trial.hands[Index(which)];
  out.clear();
  if (hand.t.empty()) {
    out.assign(trial.FrameCount(), study::HandSample{});
    return;
  }
  // The study's hands stream holds both hands on one time column; each
  // imported hand has its own, so it is aligned alone (in both slots).
  Table table(study::detail::HandsLayout(), hand.t.size());
  for (std::size_t r = 0; r < hand.t.size(); ++r) {
    double* p = table.Row(r);
    p[0] = hand.t[r];
    for (int h = 0; h < 2; ++h) {
      double* q = p + 1 + h * study::detail::kHandColumns;
      q[0] = hand.valid[r];
      q[1] = hand.trigger[r];
      PutPose(q + 2, hand.pose[r]);
    }
  }
  study::Trial scratch;
  scratch.time = trial.time;
  study::detail::AlignHands(table.csv, scratch);
  out = std::move(scratch.hands[Index(which)]);
}

void AlignObjects(const std::vector<PoseSamples>& objects, study::Trial& trial) {
  const std::size_t n = trial.FrameCount(), k_count = objects.size();
  trial.object_poses.assign(n * k_count, scene::Pose{});
  for (std::size_t k = 0; k < k_count; ++k) {
    Table table(study::detail::HeadLayout(), objects[k].t.size());  // t + one pose
    for (std::size_t r = 0; r < objects[k].t.size(); ++r) {
      table.Row(r)[0] = objects[k].t[r];
      PutPose(table.Row(r) + 1, objects[k].pose[r]);
    }
    study::Trial scratch;
    scratch.time = trial.time;
    study::detail::AlignHead(table.csv, scratch);
    for (std::size_t i = 0; i < n; ++i) trial.object_poses[i * k_count + k] = scratch.head[i];
  }
}

void ApplyTrigger(const FlagSamples& flags, Hand which, study::Trial& trial) {
  std::vector<study::HandSample>& hand = trial.hands[Index(which)];
  if (flags.t.empty()) return;
  std::size_t j = 0;
  for (std::size_t i = 0; i < trial.FrameCount(); ++i) {
    while (j + 1 < flags.t.size() && flags.t[j + 1] <= trial.time[i] + 1e-6) ++j;
    hand[i].trigger = flags.value[j] != 0;
  }
}

scene::Pose PoseAt(const PoseSamples& samples, double t) {
  const std::vector<double>& ts = samples.t;
  if (t <= ts.front()) return samples.pose.front();
  if (t >= ts.back()) return samples.pose.back();
  const std::size_t j1 = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  const std::size_t j0 = j1 - 1;
  const double alpha = (t - ts[j0]) / (ts[j1] - ts[j0]);
  scene::Pose p;
  p.position = (1.0 - alpha) * samples.pose[j0].position + alpha * samples.pose[j1].position;
  p.orientation = samples.pose[j0].orientation.slerp(alpha, samples.pose[j1].orientation);
  return p;
}

}  // namespace intentscope::importers::detail
