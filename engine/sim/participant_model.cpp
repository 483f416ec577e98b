#include "engine/sim/participant_model.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/sim/random.h"

namespace intentscope::sim {
namespace {

double MeanHiddenFraction(const SceneLayout& layout, const Eigen::Vector3d& eye) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < layout.pickables.size(); ++i) {
    if (!layout.pickables[i].top_grasp) continue;
    sum += MeasureOcclusion(layout, i, eye).hidden_fraction;
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

}  // namespace

Eigen::Vector3d FarRowGraspSite(const SceneLayout& layout, std::size_t index, const Eigen::Vector3d& eye,
                                double rim_drop) {
  const PickableInfo& p = layout.pickables[index];
  const double dz = 0.5 * p.height - std::clamp(rim_drop, 0.0, p.height);
  const double facing = std::atan2(eye.y() - p.centre.y(), eye.x() - p.centre.x());
  auto visible = [&](const Eigen::Vector3d& point) {
    const Eigen::Vector3d to = point - eye;
    const double distance = to.norm();
    const Eigen::Vector3d d = to / distance;
    for (std::size_t k = 0; k < layout.pickables.size(); ++k) {
      if (k == index) continue;
      const PickableInfo& q = layout.pickables[k];
      const auto s = RayUprightCylinder(eye, d, q.centre, q.radius, q.height);
      if (s && *s < distance - 1e-6) return false;
    }
    return true;
  };
  // The eye-facing half of the ring at 1° steps; runs of visible points,
  // each weighted by its projected width cos(δ).
  double best_weight = 0.0, best_angle = 0.0;
  double run_weight = 0.0, run_moment = 0.0;
  for (int step = -90; step <= 91; ++step) {
    const double delta = step * M_PI / 180.0;
    const double azimuth = facing + delta;
    const bool seen = step <= 90 && visible(p.centre + Eigen::Vector3d(p.radius * std::cos(azimuth),
                                                                       p.radius * std::sin(azimuth), dz));
    if (seen) {
      run_weight += std::cos(delta);
      run_moment += std::cos(delta) * delta;
      continue;
    }
    if (run_weight > best_weight) {
      best_weight = run_weight;
      best_angle = run_moment / run_weight;
    }
    run_weight = run_moment = 0.0;
  }
  if (best_weight <= 0.0) return Eigen::Vector3d(0, 0, 0.5 * p.height);
  const double azimuth = facing + best_angle;
  return Eigen::Vector3d(p.radius * std::cos(azimuth), p.radius * std::sin(azimuth), dz);
}

ParticipantModel DrawParticipant(const SceneLayout& layout, std::uint64_t seed, int index) {
  Rng rng(StreamSeed(seed, 1, static_cast<std::uint64_t>(index)));
  ParticipantModel m;
  m.id = fmt::format("P{:02d}", index + 1);

  // Eye: seated/standing position in front of the table's near edge; height
  // solved for the hidden fraction (SPEC §1: the near row hides about the
  // lower half of the far row). The hidden fraction falls monotonically with
  // eye height above the near row's top, so bisection converges.
  m.hidden_target = rng.Uniform(0.46, 0.54);
  const double eye_x = rng.Normal(0.0, 0.01);
  const double eye_y = rng.Uniform(-0.30, -0.20);
  double top = layout.table_top;
  for (const PickableInfo& p : layout.pickables) top = std::max(top, p.Top());
  double lo = top + 0.03, hi = top + 1.2;
  const bool any_far = MeanHiddenFraction(layout, Eigen::Vector3d(eye_x, eye_y, lo)) > 0.0;
  double eye_z = top + 0.40;
  if (any_far) {
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (MeanHiddenFraction(layout, Eigen::Vector3d(eye_x, eye_y, mid)) > m.hidden_target ? lo : hi) = mid;
    }
    eye_z = 0.5 * (lo + hi);
  }
  m.eye = Eigen::Vector3d(eye_x, eye_y, eye_z);
  m.head_gain = rng.Uniform(0.15, 0.35);
  m.head_lag = rng.Uniform(0.12, 0.25);
  for (Hand h : kBothHands)
    m.hand_rest[Index(h)] =
        layout.hand_rest[Index(h)] + Eigen::Vector3d(rng.Normal(0, 0.015), rng.Normal(0, 0.015), rng.Normal(0, 0.01));

  m.latency_mean = rng.Uniform(0.17, 0.24);
  m.main_sequence_intercept = rng.ClampedNormal(0.021, 0.002, 0.016, 0.026);
  m.main_sequence_slope = rng.ClampedNormal(0.0022, 0.0002, 0.0017, 0.0027);
  m.fixation_mean = rng.Uniform(0.22, 0.30);
  m.landing_sd_deg = rng.Uniform(0.25, 0.45);
  m.undershoot = rng.Uniform(0.04, 0.10);
  m.drift_sd_deg = rng.Uniform(0.08, 0.15);
  m.pursuit_lag = rng.Uniform(0.05, 0.09);
  m.silhouette_aim_bias = rng.Uniform(0.6, 0.85);
  m.grasp_site_raise = rng.Uniform(0.0, 0.01);

  m.offset_deg = rng.Uniform(0.5, 1.1);
  m.offset_angle = rng.Uniform(0.0, 2.0 * M_PI);
  m.noise_deg = rng.Uniform(0.25, 0.35);
  m.blink_rate = rng.Uniform(0.15, 0.40);
  m.blink_mean = rng.Uniform(0.13, 0.17);

  // The draws keep version 2's order and count, so that the parameters
  // after them (the hands') keep their values.
  m.p_first_target = rng.Uniform(0.5, 0.8);
  m.rim_drop = rng.Uniform(0.01, 0.03);
  rng.Uniform();  // version 2's p_obstacle_glance: the checks now fill the time they have
  m.lead_mean = rng.Uniform(0.40, 0.52);
  m.monitor_mean = rng.Uniform(0.30, 0.55);
  m.p_mid_check = rng.Uniform(0.1, 0.4);
  m.return_mean = rng.Uniform(0.32, 0.50);

  m.pick_median = rng.Uniform(1.2, 1.4);
  m.place_median = rng.Uniform(2.3, 2.5);
  m.left_slowdown = rng.Uniform(1.06, 1.14);
  m.onset_mean = rng.Uniform(0.28, 0.40);
  m.path_wobble = {rng.Uniform(0.035, 0.055), rng.Uniform(0.008, 0.015)};

  // Where this participant fixates each cylinder (docs/SIMULATION.md,
  // "Where the eyes land"): one grasped from above at its visible grasp site
  // below the rim (Johansson et al. 2001); any other at its centre, pulled
  // towards the centroid of its visible silhouette by silhouette_aim_bias
  // and, when unoccluded, slightly raised, where the gripper will not cover
  // it (version 2's aim).
  for (std::size_t i = 0; i < layout.pickables.size(); ++i) {
    const PickableInfo& p = layout.pickables[i];
    if (p.top_grasp) {
      m.pickable_aim_offset.push_back(FarRowGraspSite(layout, i, m.eye, m.rim_drop));
      continue;
    }
    const OcclusionStats occ = MeasureOcclusion(layout, i, m.eye);
    const Eigen::Vector3d aim =
        (occ.centre_direction + m.silhouette_aim_bias * (occ.visible_direction - occ.centre_direction)).normalized();
    const double distance = (p.centre - m.eye).norm();
    m.pickable_aim_offset.push_back(m.eye + aim * distance - p.centre +
                                    Eigen::Vector3d(0, 0, occ.hidden_fraction < 0.05 ? m.grasp_site_raise : 0.0));
  }
  return m;
}

}  // namespace intentscope::sim
