#include "engine/study/stream_alignment.h"

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "engine/common/input_error.h"
#include "engine/study/study_files.h"

namespace intentscope::study::detail {
namespace {

struct Bracket {
  std::size_t j0 = 0;  // the sample held by booleans
  std::size_t j1 = 0;
  double alpha = 0.0;  // value = (1 - alpha)·v[j0] + alpha·v[j1]
};

// Walks the frame times and the (strictly increasing) sample times together.
// A sample within kSnap of a frame time is taken as that frame's sample, so
// that streams already on the frame timeline (printed to 1 µs) load exactly.
class Bracketer {
 public:
  static constexpr double kSnap = 1e-6;  // s

  Bracketer(const double* table, std::size_t rows, std::size_t stride) : table_(table), rows_(rows), stride_(stride) {}

  Bracket At(double t) {
    while (j_ + 1 < rows_ && Time(j_ + 1) <= t + kSnap) ++j_;
    const double tj = Time(j_);
    if (t < tj - kSnap) return {0, 0, 0.0};                        // before the first sample
    if (tj >= t - kSnap || j_ + 1 == rows_) return {j_, j_, 0.0};  // exact, or after the last
    return {j_, j_ + 1, (t - tj) / (Time(j_ + 1) - tj)};
  }

 private:
  double Time(std::size_t j) const { return table_[j * stride_]; }
  const double* table_;
  std::size_t rows_, stride_;
  std::size_t j_ = 0;
};

Eigen::Vector3d Vec3(const double* p) { return {p[0], p[1], p[2]}; }
Eigen::Quaterniond Quat(const double* p) { return Eigen::Quaterniond(p[0], p[1], p[2], p[3]); }

// `r0`, `r1` point at x, y, z, qw, qx, qy, qz (unit quaternions).
Pose InterpolatePose(const double* r0, const double* r1, double alpha) {
  Pose pose;
  if (alpha == 0.0) {
    pose.position = Vec3(r0);
    pose.orientation = Quat(r0 + 3);
    return pose;
  }
  pose.position = (1.0 - alpha) * Vec3(r0) + alpha * Vec3(r1);
  const Eigen::Quaterniond q0 = Quat(r0 + 3), q1 = Quat(r1 + 3);
  pose.orientation = q0.coeffs() == q1.coeffs() ? q0 : q0.slerp(alpha, q1);  // shortest arc
  return pose;
}

// Normalizes the quaternion at canonical column `col` of every row; a
// zero-length quaternion is an error at its qw cell.
void NormalizeQuaternions(std::vector<double>& v, std::size_t rows, std::size_t stride, std::size_t col,
                          const CsvTable& table) {
  for (std::size_t r = 0; r < rows; ++r) {
    double* q = &v[r * stride + col];
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(n > 1e-9)) {
      throw InputError(table.file, r + 2, table.FileColumn(col), table.Name(col),
                       "zero-length quaternion (expected a unit quaternion qw, qx, qy, qz)");
    }
    for (int k = 0; k < 4; ++k) q[k] /= n;
  }
}

}  // namespace

void AlignGaze(CsvTable& table, Trial& trial) {
  constexpr std::size_t kStride = 8;
  std::vector<double>& v = table.values;
  // Directions: unit length for valid samples; an invalid sample's direction
  // (empty, NaN or zero) is replaced by the previous one so that every held
  // value is a finite unit vector.
  Eigen::Vector3d last = Eigen::Vector3d::UnitY();
  for (std::size_t r = 0; r < table.rows; ++r) {
    double* d = &v[r * kStride + 5];
    const bool valid = v[r * kStride + 1] != 0.0;
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (n > 1e-9 && std::isfinite(n)) {
      for (int k = 0; k < 3; ++k) d[k] /= n;
      last = Vec3(d);
    } else if (valid) {
      throw InputError(table.file, r + 2, table.FileColumn(5), "direction_x",
                       "zero-length gaze direction in a valid sample");
    } else {
      for (int k = 0; k < 3; ++k) d[k] = last[k];
    }
  }
  Bracketer bracketer(v.data(), table.rows, kStride);
  for (std::size_t i = 0; i < trial.FrameCount(); ++i) {
    const Bracket b = bracketer.At(trial.time[i]);
    const double* r0 = &v[b.j0 * kStride];
    const double* r1 = &v[b.j1 * kStride];
    GazeSample& g = trial.gaze.emplace_back();
    g.valid = r0[1] != 0.0;
    g.origin = (1.0 - b.alpha) * Vec3(r0 + 2) + b.alpha * Vec3(r1 + 2);
    g.direction = Vec3(r0 + 5);
    if (b.alpha != 0.0 && g.valid && r1[1] != 0.0) {
      const Eigen::Vector3d d = (1.0 - b.alpha) * Vec3(r0 + 5) + b.alpha * Vec3(r1 + 5);
      const double n = d.norm();
      if (n > 1e-9) g.direction = d / n;
    }
  }
}

void AlignHead(CsvTable& table, Trial& trial) {
  constexpr std::size_t kStride = 8;
  NormalizeQuaternions(table.values, table.rows, kStride, 4, table);
  Bracketer bracketer(table.values.data(), table.rows, kStride);
  for (std::size_t i = 0; i < trial.FrameCount(); ++i) {
    const Bracket b = bracketer.At(trial.time[i]);
    trial.head.push_back(
        InterpolatePose(&table.values[b.j0 * kStride + 1], &table.values[b.j1 * kStride + 1], b.alpha));
  }
}

void AlignHands(CsvTable& table, Trial& trial) {
  constexpr std::size_t kStride = 1 + 2 * kHandColumns;
  for (int h = 0; h < 2; ++h) NormalizeQuaternions(table.values, table.rows, kStride, 1 + h * kHandColumns + 5, table);
  Bracketer bracketer(table.values.data(), table.rows, kStride);
  for (std::size_t i = 0; i < trial.FrameCount(); ++i) {
    const Bracket b = bracketer.At(trial.time[i]);
    for (int h = 0; h < 2; ++h) {
      const double* r0 = &table.values[b.j0 * kStride + 1 + h * kHandColumns];
      const double* r1 = &table.values[b.j1 * kStride + 1 + h * kHandColumns];
      HandSample& s = trial.hands[h].emplace_back();
      s.valid = r0[0] != 0.0;
      s.trigger = r0[1] != 0.0;
      s.pose = InterpolatePose(r0 + 2, r1 + 2, b.alpha);
    }
  }
}

void AlignObjects(CsvTable& table, Trial& trial) {
  const std::size_t objects = trial.object_ids.size();
  const std::size_t stride = 1 + 7 * objects;
  for (std::size_t k = 0; k < objects; ++k)
    NormalizeQuaternions(table.values, table.rows, stride, 1 + 7 * k + 3, table);
  trial.object_poses.reserve(trial.FrameCount() * objects);
  Bracketer bracketer(table.values.data(), table.rows, stride);
  for (std::size_t i = 0; i < trial.FrameCount(); ++i) {
    const Bracket b = bracketer.At(trial.time[i]);
    for (std::size_t k = 0; k < objects; ++k) {
      trial.object_poses.push_back(
          InterpolatePose(&table.values[b.j0 * stride + 1 + 7 * k], &table.values[b.j1 * stride + 1 + 7 * k], b.alpha));
    }
  }
}

}  // namespace intentscope::study::detail
