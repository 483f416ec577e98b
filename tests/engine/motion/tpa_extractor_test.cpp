#include "engine/motion/tpa_extractor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <random>
#include <span>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/motion/arc_length_avx2.h"
#include "engine/motion/arc_length_kernels.h"
#include "engine/motion/bhattacharyya.h"
#include "engine/motion/hobby_spline.h"
#include "engine/scene/scene_json.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/shared_data.h"

namespace intentscope::motion {
namespace {

scene::Scene DemoScene() { return scene::LoadScene(testing::ResourceDir() / "scenes/pick-place-12.json"); }

// A minimum-jerk reach from `from` to `to` over `duration` s at 120 Hz.
std::vector<Eigen::Vector3d> Reach(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double duration) {
  std::vector<Eigen::Vector3d> out;
  const int n = static_cast<int>(duration * 120.0);
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const double m = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    out.push_back(from + m * (to - from));
  }
  return out;
}

TpaFrame Frame(double time, const Eigen::Vector3d& hand) {
  TpaFrame f;
  f.time = time;
  f.hand_position = hand;
  f.hand_valid = true;
  f.other_hand_position = Eigen::Vector3d(-0.25, 0.05, 0.2);
  f.other_hand_valid = true;
  return f;
}

std::size_t ArgMax(std::span<const double> v) {
  return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}

TEST(TpaExtractorTest, TargetsArePickablesPlaceablesAndTheOtherHandInSceneOrder) {
  const scene::Scene s = DemoScene();
  const TpaExtractor right(s, Hand::kRight);
  EXPECT_THAT(right.target_ids(), ::testing::ElementsAre("a0", "a1", "a2", "a3", "a4", "a5", "b0", "b1", "b2", "b3",
                                                         "b4", "b5", "hand_left"));
  const TpaExtractor left(s, Hand::kLeft);
  EXPECT_EQ(left.target_ids().back(), "hand_right");
  EXPECT_EQ(left.target_count(), 13u);
  EXPECT_EQ(right.TargetOf(*s.IndexOf("a3")), 3u);
  EXPECT_FALSE(right.TargetOf(*s.IndexOf("hand_right")).has_value());
  EXPECT_FALSE(right.TargetOf(*s.IndexOf("table")).has_value());
}

TEST(TpaExtractorTest, NoPredictionBeforeTheFirstValidSample) {
  TpaExtractor tpa(DemoScene(), Hand::kRight);
  tpa.Reset();
  TpaFrame f = Frame(0.0, Eigen::Vector3d(0.25, 0.05, 0.2));
  f.hand_valid = false;
  const auto out = tpa.Update(f);
  EXPECT_FALSE(tpa.has_prediction());
  EXPECT_TRUE(std::all_of(out.begin(), out.end(), [](double v) { return v == 0.0; }));
}

TEST(TpaExtractorTest, ReachTowardsEachPickableMakesItTheMostLikelyTargetNearTheEnd) {
  const scene::Scene s = DemoScene();
  TpaExtractor tpa(s, Hand::kRight);
  const Eigen::Vector3d start(0.25, 0.05, 0.2);
  for (std::size_t i : s.pickables()) {
    const scene::SceneObject& o = s.object(i);
    const Eigen::Vector3d grasp = o.pose.position + Eigen::Vector3d(0, 0, 0.5 * o.shape.height());
    const auto path = Reach(start, grasp, 1.2);
    tpa.Reset();
    std::vector<double> own;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const auto out = tpa.Update(Frame(static_cast<double>(k) / 120.0, path[k]));
      const double sum = std::accumulate(out.begin(), out.end(), 0.0);
      ASSERT_NEAR(sum, 1.0, 1e-12);
      for (double v : out) ASSERT_TRUE(std::isfinite(v) && v >= 0.0 && v <= 1.0);
      own.push_back(out[*tpa.TargetOf(i)]);
    }
    // 0.1 s before contact, the hand is about to land on top of the object.
    const std::size_t late = path.size() - 13;
    tpa.Reset();
    for (std::size_t k = 0; k <= late; ++k) tpa.Update(Frame(static_cast<double>(k) / 120.0, path[k]));
    EXPECT_EQ(tpa.target_ids()[ArgMax(tpa.tpa())], o.id);
    EXPECT_GT(own[late], own[path.size() / 4]) << o.id;
  }
}

TEST(TpaExtractorTest, HeldObjectNeverDominatesInThePlacePhase) {
  const scene::Scene s = DemoScene();
  TpaExtractor tpa(s, Hand::kRight);
  const std::size_t a3 = *s.IndexOf("a3");
  const std::vector<std::string> columns = {"a3"};
  tpa.Reset(columns);
  const auto path = Reach(Eigen::Vector3d(0.0, 0.3, 0.25), Eigen::Vector3d(0.33, 0.4, 0.15), 2.0);
  for (std::size_t k = 0; k < path.size(); ++k) {
    // The held cylinder travels with the hand, 0.1 m below it.
    const scene::Pose held{path[k] - Eigen::Vector3d(0, 0, 0.1), Eigen::Quaterniond::Identity()};
    TpaFrame f = Frame(static_cast<double>(k) / 120.0, path[k]);
    f.object_poses = std::span<const scene::Pose>(&held, 1);
    f.held_object = a3;
    const auto out = tpa.Update(f);
    const std::size_t t = *tpa.TargetOf(a3);
    const auto z = tpa.distances();
    double max_other = 0.0;
    for (std::size_t o = 0; o < z.size(); ++o)
      if (o != t) max_other = std::max(max_other, z[o]);
    ASSERT_NEAR(z[t], tpa.params().held_object_margin * max_other, 1e-12);
    ASSERT_LE(out[t], *std::min_element(out.begin(), out.end()) + 1e-15);
  }
  EXPECT_EQ(tpa.target_ids()[ArgMax(tpa.tpa())], "b4");
}

TEST(TpaExtractorTest, TrackingLossIsBridgedThenDropped) {
  TpaExtractor tpa(DemoScene(), Hand::kRight);
  tpa.Reset();
  const auto path = Reach(Eigen::Vector3d(0.25, 0.05, 0.2), Eigen::Vector3d(0.0, 0.3, 0.2), 1.0);
  double t = 0.0;
  for (int k = 0; k < 40; ++k, t += 1.0 / 120) tpa.Update(Frame(t, path[k]));
  TpaFrame lost = Frame(t, Eigen::Vector3d::Zero());
  lost.hand_valid = false;
  tpa.Update(lost);
  EXPECT_TRUE(tpa.has_prediction());
  lost.time = t + 0.3;  // beyond max_coast (0.25 s)
  const auto out = tpa.Update(lost);
  EXPECT_FALSE(tpa.has_prediction());
  EXPECT_TRUE(std::all_of(out.begin(), out.end(), [](double v) { return v == 0.0; }));
}

TEST(TpaExtractorTest, RejectsTimeThatDoesNotIncrease) {
  TpaExtractor tpa(DemoScene(), Hand::kRight);
  tpa.Reset();
  tpa.Update(Frame(0.5, Eigen::Vector3d(0.25, 0.05, 0.2)));
  try {
    tpa.Update(Frame(0.5, Eigen::Vector3d(0.25, 0.05, 0.2)));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "time");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("after 0.5 s"));
  }
}

TEST(TpaExtractorTest, RejectsBadParameters) {
  TpaParams p;
  p.temperature = 0.0;
  EXPECT_THROW(TpaExtractor(DemoScene(), Hand::kRight, p), InputError);
  p = TpaParams{};
  p.horizon_max = 0.05;
  try {
    TpaExtractor(DemoScene(), Hand::kRight, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "horizon_max");
  }
}

TEST(TpaExtractorTest, DistancesEqualTheSpecFormulaWithTheGeneralBhattacharyya) {
  // The extractor uses a scalar closed form while the filter covariance is
  // isotropic; recompute z_o from the kept best paths with the general
  // (Cholesky) D_B and the filter's full prediction covariance.
  const scene::Scene s = DemoScene();
  TpaExtractor tpa(s, Hand::kRight);
  tpa.Reset();
  const auto path = Reach(Eigen::Vector3d(0.25, 0.05, 0.2), Eigen::Vector3d(-0.1, 0.35, 0.25), 1.2);
  for (std::size_t k = 0; k < path.size(); ++k) {
    tpa.Update(Frame(static_cast<double>(k) / 120.0, path[k]));
    if (k % 20 != 5) continue;
    for (std::size_t t = 0; t < tpa.target_count(); ++t) {
      const TpaTargetPath& best = tpa.paths()[t];
      ASSERT_TRUE(best.valid);
      double z = 0.0;
      for (int j = 0; j < kTpaPoints; ++j) {
        const double tau = best.horizon * (j + 1) / kTpaPoints;
        const double sigma =
            tpa.params().sigma_hand + (tpa.params().sigma_target - tpa.params().sigma_hand) * (j + 1) / kTpaPoints;
        const double db =
            BhattacharyyaDistance<3>(tpa.filter().PredictedPosition(tau), tpa.filter().PredictedPositionCovariance(tau),
                                     best.spline[j], sigma * sigma * Eigen::Matrix3d::Identity());
        z += (2.0 - best.hand_direction.dot(best.tangent[j])) * db;
        EXPECT_NEAR((best.hand[j] - tpa.filter().PredictedPosition(tau)).norm(), 0.0, 1e-12);
      }
      EXPECT_NEAR(tpa.distances()[t], z, 1e-9 * (1.0 + z)) << "frame " << k << " target " << tpa.target_ids()[t];
    }
  }
}

// The one-segment SampleByArcLength before the arc-length tables were batched
// and the kernels vectorized (engine/motion/hobby_spline_sampling.h, verbatim
// but for its SSE2 square roots): the batched, SSE2 and AVX2 paths must give
// its values bit for bit, so TPA is unchanged.
template <int kSamples>
double ReferenceSampleByArcLength(const CubicBezier3d& segment, std::array<Eigen::Vector3d, kSamples>& points,
                                  std::array<Eigen::Vector3d, kSamples>& tangents) {
  constexpr int kChords = 32;
  std::array<double, kChords + 1> cumulative;
  cumulative[0] = 0.0;
  // The chords' vectors by forward differences of the cubic in power form,
  // B(u) = a u³ + b u² + c u + p0: three vector additions per chord instead of
  // a Bernstein evaluation (rounding drift over 32 steps ≈ 1e−15 m).
  constexpr double h = 1.0 / kChords;
  const Eigen::Vector3d c = 3.0 * (segment.c0 - segment.p0);
  const Eigen::Vector3d b = 3.0 * (segment.c1 - 2.0 * segment.c0 + segment.p0);
  const Eigen::Vector3d a = segment.p1 - 3.0 * segment.c1 + 3.0 * segment.c0 - segment.p0;
  Eigen::Vector3d d1 = a * (h * h * h) + b * (h * h) + c * h;  // B(h) − B(0)
  Eigen::Vector3d d2 = a * (6.0 * h * h * h) + b * (2.0 * h * h);
  const Eigen::Vector3d d3 = a * (6.0 * h * h * h);
  // Squared chord lengths first, then the square roots two at a time (SSE2's
  // sqrtpd is the same correctly rounded sqrt as the scalar one), so the
  // roots leave the forward-difference chain; then the running sum in order.
  std::array<double, kChords> chord_length;
  for (int i = 0; i < kChords; ++i) {
    chord_length[i] = d1.squaredNorm();
    d1 += d2;
    d2 += d3;
  }
  for (double& l : chord_length) l = std::sqrt(l);
  for (int i = 1; i <= kChords; ++i) cumulative[i] = cumulative[i - 1] + chord_length[i - 1];
  const double length = cumulative[kChords];
  int chord = 0;
  for (int j = 0; j < kSamples; ++j) {
    double u = 1.0;
    if (j + 1 < kSamples && length > 0.0) {
      const double target = length * static_cast<double>(j + 1) / kSamples;
      while (chord < kChords - 1 && cumulative[chord + 1] < target) ++chord;
      const double span = cumulative[chord + 1] - cumulative[chord];
      const double fraction = span > 0.0 ? (target - cumulative[chord]) / span : 0.0;
      u = (chord + fraction) / kChords;
    }
    points[j] = u == 1.0 ? segment.p1 : segment.Evaluate(u);
    Eigen::Vector3d tangent = segment.Derivative(u);
    // At an end whose control point coincides with it the derivative vanishes;
    // the second-order direction is then towards the other control point.
    if (tangent.squaredNorm() < 1e-24) tangent = u > 0.5 ? segment.p1 - segment.c0 : segment.c1 - segment.p0;
    const double norm = tangent.norm();
    tangents[j] = norm > 1e-12 ? Eigen::Vector3d(tangent / norm) : Eigen::Vector3d::Zero();
  }
  return length;
}

// TPA-like segments (random hand states and targets, as HobbySegment makes
// them) and degenerate ones: a point, coincident control points, a line.
std::vector<CubicBezier3d> SamplingSegments() {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> coordinate(-0.5, 0.5);
  const auto random_vector = [&] { return Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng)); };
  std::vector<CubicBezier3d> out;
  for (int i = 0; i < 500; ++i) {
    out.push_back(HobbySegment(random_vector(), random_vector(), random_vector(), random_vector()));
  }
  const Eigen::Vector3d a(0.1, 0.2, 0.3), b(-0.2, 0.4, 0.1), c(0.3, -0.1, 0.2);
  out.push_back(CubicBezier3d{a, a, a, a});
  out.push_back(CubicBezier3d{a, a, b, c});
  out.push_back(CubicBezier3d{a, b, c, c});
  out.push_back(CubicBezier3d{a, a, c, c});
  out.push_back(CubicBezier3d{a, (2 * a + c) / 3, (a + 2 * c) / 3, c});
  return out;
}

void ExpectSameSamples(const std::array<Eigen::Vector3d, 8>& points, const std::array<Eigen::Vector3d, 8>& tangents,
                       const std::array<Eigen::Vector3d, 8>& expected_points,
                       const std::array<Eigen::Vector3d, 8>& expected_tangents, std::size_t segment) {
  for (int j = 0; j < 8; ++j) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(points[j][k], expected_points[j][k]) << "segment " << segment << " sample " << j;
      ASSERT_EQ(tangents[j][k], expected_tangents[j][k]) << "segment " << segment << " sample " << j;
    }
  }
}

TEST(TpaExtractorTest, BatchedVectorizedArcLengthSamplingEqualsTheOneSegmentReference) {
  const std::vector<CubicBezier3d> segments = SamplingSegments();
  std::vector<std::array<Eigen::Vector3d, 8>> points(segments.size()), tangents(segments.size());
  std::vector<double> lengths(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    lengths[i] = ReferenceSampleByArcLength<8>(segments[i], points[i], tangents[i]);
  }
  std::array<Eigen::Vector3d, 8> p, t;
  for (std::size_t i = 0; i < segments.size(); ++i) {  // one segment, dispatched kernel
    ASSERT_EQ(SampleByArcLength<8>(segments[i], p, t), lengths[i]) << i;
    ExpectSameSamples(p, t, points[i], tangents[i], i);
  }
  // Batches of every size against a short last batch, through both kernels.
  std::vector<ArcLengthTable> tables(segments.size());
  for (std::size_t batch = 1; batch <= 9; ++batch) {
    for (std::size_t first = 0; first < segments.size(); first += batch) {
      const std::size_t n = std::min(batch, segments.size() - first);
      ArcLengthTables(std::span(segments).subspan(first, n), std::span(tables).subspan(first, n));
    }
    for (std::size_t i = 0; i < segments.size(); ++i) {
      ASSERT_EQ(SampleByArcLength<8>(segments[i], tables[i], p, t), lengths[i]) << i;
      ExpectSameSamples(p, t, points[i], tangents[i], i);
      const double generic_length = arc_length_kernels::Sample<arc_length_kernels::Lanes2, 8>(
          segments[i].p0.data(), tables[i].data(), p[0].data(), t[0].data());
      ASSERT_EQ(generic_length, lengths[i]) << i;
      ExpectSameSamples(p, t, points[i], tangents[i], i);
      if (avx2::Available()) {
        ASSERT_EQ(avx2::SampleByArcLength8(segments[i].p0.data(), tables[i].data(), p[0].data(), t[0].data()),
                  lengths[i]);
        ExpectSameSamples(p, t, points[i], tangents[i], i);
      }
    }
  }
  std::vector<ArcLengthTable> generic(segments.size());
  arc_length_kernels::Tables<arc_length_kernels::Lanes2>(segments[0].p0.data(), static_cast<long>(segments.size()),
                                                         generic[0].data());
  EXPECT_EQ(generic, tables);
}

TEST(TpaExtractorTest, UpdateDoesNotAllocate) {
  TpaExtractor tpa(DemoScene(), Hand::kRight);
  const std::vector<std::string> columns = {"a0", "a1", "a2", "a3", "a4", "a5"};
  const auto path = Reach(Eigen::Vector3d(0.25, 0.05, 0.2), Eigen::Vector3d(0.0, 0.3, 0.2), 1.0);
  std::vector<scene::Pose> poses(6);
  const long before = testing::AllocationCount();
  tpa.Reset(columns);
  for (std::size_t k = 0; k < path.size(); ++k) {
    TpaFrame f = Frame(static_cast<double>(k) / 120.0, path[k]);
    f.object_poses = poses;
    tpa.Update(f);
  }
  EXPECT_EQ(testing::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace intentscope::motion
