#include "engine/motion/hobby_spline.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "engine/common/input_error.h"
#include "engine/common/kernel_env.h"
#include "engine/motion/arc_length_avx2.h"
#include "engine/motion/arc_length_kernels.h"

namespace intentscope::motion {
namespace {

[[noreturn]] void Fail(const char* field, const std::string& problem) {
  throw InputError("<hobby spline>", 0, 0, field, problem);
}

template <typename V>
void RequireFinite(const V& v, const char* field) {
  if (!v.allFinite()) Fail(field, "expected finite coordinates");
}

template <typename V>
V UnitDirection(const V& d, const char* field) {
  RequireFinite(d, field);
  const double n = d.norm();
  if (!(n > 0.0)) Fail(field, "expected a non-zero direction");
  return d / n;
}

void RequireTension(const HobbyTension& t) {
  if (!std::isfinite(t.start) || t.start < 0.75) {
    Fail("tension", fmt::format("expected a tension of at least 0.75 (MetaPost), got {}", t.start));
  }
  if (!std::isfinite(t.end) || t.end < 0.75) {
    Fail("tension", fmt::format("expected a tension of at least 0.75 (MetaPost), got {}", t.end));
  }
}

// The angles of a segment relative to its chord, in the form the velocity
// function needs; 2D and 3D reduce to this.
struct ChordAngles {
  double ct, cf;    // cos θ, cos φ
  double st_sf;     // sin θ · sin φ (signed; 3D: −p0·p1)
  double st2, sf2;  // sin² θ, sin² φ
  double abs_st, abs_sf;
};

// ρ, σ of MetaPost's set_controls, including the `atleast` bound.
void Velocities(const ChordAngles& a, const HobbyTension& t, double& rr, double& ss) {
  // (sθ − sφ/16)(sφ − sθ/16) = (1 + 1/256) sθsφ − (sθ² + sφ²)/16, symmetric in θ, φ.
  const double product = (1.0 + 1.0 / 256.0) * a.st_sf - (a.st2 + a.sf2) / 16.0;
  const auto velocity = [product](double ct, double cf, double tension) {
    const double num = (2.0 + std::sqrt(2.0) * product * (ct - cf)) / tension;
    const double denom = 3.0 + 1.5 * (std::sqrt(5.0) - 1.0) * ct + 1.5 * (3.0 - std::sqrt(5.0)) * cf;
    return num / 4.0 >= denom ? 4.0 : num / denom;
  };
  rr = velocity(a.ct, a.cf, t.start);
  ss = velocity(a.cf, a.ct, t.end);
  if ((t.start_at_least || t.end_at_least) && a.st_sf >= 0.0) {
    double sine = a.abs_st * a.cf + a.abs_sf * a.ct;  // sin(θ + φ)
    if (sine > 0.0) {
      sine *= 1.0 + 1.0 / 4096.0;  // MetaPost's safety factor
      if (t.start_at_least && a.abs_sf < rr * sine) rr = a.abs_sf / sine;
      if (t.end_at_least && a.abs_st < ss * sine) ss = a.abs_st / sine;
    }
  }
}

// MetaPost's curl_ratio: γ the curl, α = 1/(tension at the curl end),
// β = 1/(tension at the other end); clamped at 4. Hobby's value is
// ((3−α)α²γ + β³) / (α³γ + (3−β)β²), which MetaPost evaluates in two branches
// (mp.w §curl_ratio). For α > β the branch divides the squared ratio ff by the
// fixed-point constant 1365 ≈ 2¹²/3 (kept in double mode as 1365/65536, applied
// to a fraction scaled by 4096), i.e. it uses 4096·65536/1365 ≈ 196 654 where
// the formula has 3: `mpost -numbersystem=double` then gives a curl ratio of
// nearly 0. We reproduce what MetaPost does (tests/data/hobby/ pins it); with
// equal tensions (α = β, the CLI and TPA cases) both branches are exact.
double CurlRatio(double gamma, double curl_end_tension, double other_tension) {
  const double alpha = 1.0 / curl_end_tension;
  const double beta = 1.0 / other_tension;
  double num = 0.0, denom = 0.0;
  if (alpha <= beta) {
    num = (3.0 - alpha) * alpha * alpha * gamma + beta * beta * beta;
    denom = alpha * alpha * alpha * gamma + (3.0 - beta) * beta * beta;
  } else {
    constexpr double kMetaPostOneThirdOfTwelveBits = 4096.0 * 65536.0 / 1365.0;
    const double ff = (beta / alpha) * (beta / alpha);
    num = gamma * (3.0 - alpha) + beta * ff;
    denom = gamma * alpha + kMetaPostOneThirdOfTwelveBits * ff - beta * ff;
  }
  return num >= 4.0 * denom ? 4.0 : num / denom;
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

template <int D>
CubicBezier<D> Assemble(const Eigen::Matrix<double, D, 1>& z0, const Eigen::Matrix<double, D, 1>& u0,
                        const Eigen::Matrix<double, D, 1>& z1, const Eigen::Matrix<double, D, 1>& u1, double length,
                        double rr, double ss) {
  return CubicBezier<D>{z0, z0 + (rr * length) * u0, z1 - (ss * length) * u1, z1};
}

}  // namespace

double HobbyVelocity(double sin_theta, double cos_theta, double sin_phi, double cos_phi, double tension) {
  ChordAngles a{cos_theta,           cos_phi,          sin_theta * sin_phi, sin_theta * sin_theta, sin_phi * sin_phi,
                std::abs(sin_theta), std::abs(sin_phi)};
  double rr = 0.0, ss = 0.0;
  Velocities(a, HobbyTension{tension, tension, false, false}, rr, ss);
  return rr;
}

CubicBezier2d HobbySegment(const Eigen::Vector2d& z0, const Eigen::Vector2d& d0, const Eigen::Vector2d& z1,
                           const Eigen::Vector2d& d1, const HobbyTension& tension) {
  RequireFinite(z0, "p0");
  RequireFinite(z1, "p1");
  const Eigen::Vector2d u0 = UnitDirection(d0, "d0");
  const Eigen::Vector2d u1 = UnitDirection(d1, "d1");
  RequireTension(tension);
  const Eigen::Vector2d chord = z1 - z0;
  const double length = chord.norm();
  if (!(length > 0.0)) return CubicBezier2d{z0, z0, z0, z0};
  const Eigen::Vector2d c = chord / length;
  const double st = Cross(c, u0);  // sin θ: chord → d0
  const double sf = Cross(u1, c);  // sin φ: d1 → chord
  ChordAngles a{c.dot(u0), c.dot(u1), st * sf, st * st, sf * sf, std::abs(st), std::abs(sf)};
  double rr = 0.0, ss = 0.0;
  Velocities(a, tension, rr, ss);
  return Assemble<2>(z0, u0, z1, u1, length, rr, ss);
}

CubicBezier3d HobbySegment(const Eigen::Vector3d& z0, const Eigen::Vector3d& d0, const Eigen::Vector3d& z1,
                           const Eigen::Vector3d& d1, const HobbyTension& tension) {
  RequireFinite(z0, "p0");
  RequireFinite(z1, "p1");
  const Eigen::Vector3d u0 = UnitDirection(d0, "d0");
  const Eigen::Vector3d u1 = UnitDirection(d1, "d1");
  RequireTension(tension);
  const Eigen::Vector3d chord = z1 - z0;
  const double length = chord.norm();
  if (!(length > 0.0)) return CubicBezier3d{z0, z0, z0, z0};
  const Eigen::Vector3d c = chord / length;
  const double ct = c.dot(u0);
  const double cf = c.dot(u1);
  const Eigen::Vector3d perp0 = u0 - ct * c;
  const Eigen::Vector3d perp1 = u1 - cf * c;
  const double st2 = perp0.squaredNorm();
  const double sf2 = perp1.squaredNorm();
  ChordAngles a{ct, cf, -perp0.dot(perp1), st2, sf2, std::sqrt(st2), std::sqrt(sf2)};
  double rr = 0.0, ss = 0.0;
  Velocities(a, tension, rr, ss);
  return Assemble<3>(z0, u0, z1, u1, length, rr, ss);
}

namespace {

// Free end, in the chord's frame: the start makes the signed angle θ with the
// chord (st, ct); the curl puts the end direction at φ = ff · θ.
template <int D>
CubicBezier<D> FreeEnd(const Eigen::Matrix<double, D, 1>& z0, const Eigen::Matrix<double, D, 1>& u0,
                       const Eigen::Matrix<double, D, 1>& z1, const Eigen::Matrix<double, D, 1>& c,
                       const Eigen::Matrix<double, D, 1>& normal, double length, double st, double ct, double curl,
                       const HobbyTension& tension) {
  const double ff = CurlRatio(curl, tension.end, tension.start);
  const double phi = ff * std::atan2(st, ct);
  const double sf = std::sin(phi);
  const double cf = std::cos(phi);
  // d1 = cos φ · ĉ − sin φ · n̂, n̂ the chord turned towards d0 (2D: +90°).
  const Eigen::Matrix<double, D, 1> u1 = cf * c - sf * normal;
  ChordAngles a{ct, cf, st * sf, st * st, sf * sf, std::abs(st), std::abs(sf)};
  double rr = 0.0, ss = 0.0;
  Velocities(a, tension, rr, ss);
  return Assemble<D>(z0, u0, z1, u1, length, rr, ss);
}

void RequireCurl(double curl) {
  if (!std::isfinite(curl) || curl < 0.0) {
    Fail("curl", fmt::format("expected a finite curl >= 0, got {}", curl));
  }
}

}  // namespace

CubicBezier2d HobbySegmentFreeEnd(const Eigen::Vector2d& z0, const Eigen::Vector2d& d0, const Eigen::Vector2d& z1,
                                  double curl, const HobbyTension& tension) {
  RequireFinite(z0, "p0");
  RequireFinite(z1, "p1");
  const Eigen::Vector2d u0 = UnitDirection(d0, "d0");
  RequireTension(tension);
  RequireCurl(curl);
  const Eigen::Vector2d chord = z1 - z0;
  const double length = chord.norm();
  if (!(length > 0.0)) return CubicBezier2d{z0, z0, z0, z0};
  const Eigen::Vector2d c = chord / length;
  const Eigen::Vector2d normal(-c.y(), c.x());
  return FreeEnd<2>(z0, u0, z1, c, normal, length, Cross(c, u0), c.dot(u0), curl, tension);
}

CubicBezier3d HobbySegmentFreeEnd(const Eigen::Vector3d& z0, const Eigen::Vector3d& d0, const Eigen::Vector3d& z1,
                                  double curl, const HobbyTension& tension) {
  RequireFinite(z0, "p0");
  RequireFinite(z1, "p1");
  const Eigen::Vector3d u0 = UnitDirection(d0, "d0");
  RequireTension(tension);
  RequireCurl(curl);
  const Eigen::Vector3d chord = z1 - z0;
  const double length = chord.norm();
  if (!(length > 0.0)) return CubicBezier3d{z0, z0, z0, z0};
  const Eigen::Vector3d c = chord / length;
  const double ct = c.dot(u0);
  const Eigen::Vector3d perp = u0 - ct * c;
  const double st = perp.norm();  // θ ≥ 0 in the plane of chord and d0
  const Eigen::Vector3d normal = st > 0.0 ? Eigen::Vector3d(perp / st) : Eigen::Vector3d::Zero();
  return FreeEnd<3>(z0, u0, z1, c, normal, length, st, ct, curl, tension);
}

namespace {

// The layouts arc_length_kernels.h works on.
static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double) && sizeof(CubicBezier3d) == 12 * sizeof(double) &&
              sizeof(ArcLengthTable) == (kArcLengthChords + 1) * sizeof(double));

const double* Data(const CubicBezier3d& s) { return s.p0.data(); }

}  // namespace

namespace avx2 {

bool Available() {
#if defined(INTENTSCOPE_MOTION_AVX2)
  static const bool available = [] {
    if (GenericKernelsRequested()) return false;
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return available;
#else
  return false;
#endif
}

}  // namespace avx2

void ArcLengthTables(std::span<const CubicBezier3d> segments, std::span<ArcLengthTable> tables) {
  assert(segments.size() == tables.size());
  if (segments.empty()) return;
  const auto n = static_cast<long>(segments.size());
  if (avx2::Available()) {
    avx2::ArcLengthTables(Data(segments[0]), n, tables[0].data());
  } else {
    arc_length_kernels::Tables<arc_length_kernels::Lanes2>(Data(segments[0]), n, tables[0].data());
  }
}

template <>
double SampleByArcLength<8>(const CubicBezier3d& segment, const ArcLengthTable& table,
                            std::array<Eigen::Vector3d, 8>& points, std::array<Eigen::Vector3d, 8>& tangents) {
  double* p = points[0].data();
  double* t = tangents[0].data();
  if (avx2::Available()) return avx2::SampleByArcLength8(Data(segment), table.data(), p, t);
  return arc_length_kernels::Sample<arc_length_kernels::Lanes2, 8>(Data(segment), table.data(), p, t);
}

template <>
double SampleByArcLength<8>(const CubicBezier3d& segment, std::array<Eigen::Vector3d, 8>& points,
                            std::array<Eigen::Vector3d, 8>& tangents) {
  ArcLengthTable table;
  ArcLengthTables({&segment, 1}, {&table, 1});
  return SampleByArcLength<8>(segment, table, points, tangents);
}

}  // namespace intentscope::motion
