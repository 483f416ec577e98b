#include "widgets/sceneview/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace intentscope::widgets {
namespace {
constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;
}

OrbitCamera::OrbitCamera() = default;

QVector3D OrbitCamera::position() const {
  const float yaw = m_yaw * kDegree;
  const float pitch = m_pitch * kDegree;
  // Yaw 0 puts the camera on the participant's side (−y of the target).
  const QVector3D back(std::sin(yaw) * std::cos(pitch), -std::cos(yaw) * std::cos(pitch),
                       std::sin(pitch));
  return m_target + m_distance * back;
}

QMatrix4x4 OrbitCamera::view() const {
  QMatrix4x4 view;
  view.lookAt(position(), m_target, QVector3D(0, 0, 1));
  return view;
}

void OrbitCamera::orbit(float dxPixels, float dyPixels) {
  m_yaw -= 0.3f * dxPixels;
  m_pitch = std::clamp(m_pitch + 0.3f * dyPixels, -89.0f, 89.0f);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, float pixelsPerMetreAtTarget) {
  if (pixelsPerMetreAtTarget <= 0.0f) return;
  const QVector3D forward = (m_target - position()).normalized();
  const QVector3D right = QVector3D::crossProduct(forward, QVector3D(0, 0, 1)).normalized();
  const QVector3D up = QVector3D::crossProduct(right, forward);
  m_target += (-dxPixels * right + dyPixels * up) / pixelsPerMetreAtTarget;
}

void OrbitCamera::zoom(float wheelSteps) {
  m_distance = std::clamp(m_distance * std::pow(0.85f, wheelSteps / 120.0f), 0.05f, 20.0f);
}

}  // namespace intentscope::widgets
