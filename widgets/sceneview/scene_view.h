#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <QMatrix4x4>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWidget>
#include <QPoint>

#include "engine/study/study.h"
#include "widgets/sceneview/mesh.h"
#include "widgets/sceneview/orbit_camera.h"
#include "widgets/sceneview/scene_overlay.h"

class QOpenGLFramebufferObject;
class QOpenGLShaderProgram;
class QPainter;

namespace intentscope::widgets {

class GpuMesh;

/// The 3D replay view (SPEC §11): an OpenGL 3.3 core widget drawing the
/// study's scene at one frame of one trial — table, cylinders and coasters in
/// their colours, both grippers as meshes, the gaze ray with its 1° footprint
/// on the first surface it meets, the winning AOI's bounding box with its
/// value, and the motion overlay (predicted hand path, splines ∝ TPA).
///
/// Mouse: left drag orbits, right or middle drag pans, wheel zooms. GL
/// resources are created in initializeGL() and released when the context is
/// about to be destroyed; meshes stay in CPU memory (Mesh) across contexts.
class SceneView : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
  Q_OBJECT

 public:
  enum class CameraMode { kOrbit, kParticipantEye };

  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// Whether initializeGL() obtained a 3.3 core context; false until the
  /// widget is first shown, and false for good when the driver refused.
  bool glReady() const { return m_glReady; }
  QString glError() const { return m_glError; }

  /// The study whose scene is drawn; keeps it alive. nullptr clears the view.
  void setStudy(std::shared_ptr<const study::Study> study);
  /// The trial to replay (owned by the study set above), or nullptr for the
  /// scene's initial poses.
  void setTrial(const study::Trial* trial);
  const study::Trial* trial() const { return m_trial; }
  /// Moves to the last frame at or before `seconds` (clamped to the trial).
  void setTime(double seconds);
  double time() const { return m_time; }
  /// Index of the frame drawn; 0 without a trial.
  std::size_t frame() const { return m_frame; }

  /// Replaces both grippers' mesh (in the gripper frame, metres).
  void setGripperMesh(Mesh mesh);
  const Mesh& gripperMesh() const { return m_gripperMesh; }
  void setAoiHighlight(std::optional<AoiHighlight> highlight);
  void setMotionOverlay(MotionOverlay overlay);

  void setCameraMode(CameraMode mode);
  CameraMode cameraMode() const { return m_cameraMode; }
  OrbitCamera& camera() { return m_camera; }

 signals:
  /// Emitted once if no usable OpenGL 3.3 context could be created, or a
  /// shader failed to build; the message names the problem.
  void glFailed(const QString& message);

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  struct Drawable {
    std::size_t sceneIndex = 0;
    std::unique_ptr<GpuMesh> mesh;
  };

  void fail(const QString& message);
  void releaseGl();
  void rebuildSceneMeshes();
  void uploadGripper();
  bool buildPrograms();
  /// world_from_object of scene object `index` at the current frame.
  QMatrix4x4 objectTransform(std::size_t index, bool* tracked) const;
  QMatrix4x4 viewMatrix(QVector3D* cameraPosition) const;
  QMatrix4x4 projection() const;
  const study::GazeSample* currentGaze() const;
  float renderGazeDistance();
  void drawSolids(QOpenGLShaderProgram& program, bool transparentPass);
  void drawOverlays(const QMatrix4x4& viewProjection, const QVector3D& cameraPosition,
                    float gazeDistance);
  friend class SceneLabelOverlay;
  /// Paints object ids, the AOI value and the trial/time line; called by the
  /// raster overlay widget (text drawn on the GL surface would leave GL glyph
  /// caches in Qt's font engines that outlive the context).
  void paintLabels(QPainter& painter) const;

  bool m_glReady = false;
  bool m_glFailed = false;
  QString m_glError;

  std::shared_ptr<const study::Study> m_study;
  const study::Trial* m_trial = nullptr;
  double m_time = 0.0;
  std::size_t m_frame = 0;
  Mesh m_gripperMesh;
  bool m_sceneDirty = true;
  bool m_gripperDirty = true;
  std::optional<AoiHighlight> m_aoi;
  MotionOverlay m_motion;

  CameraMode m_cameraMode = CameraMode::kOrbit;
  OrbitCamera m_camera;
  QPoint m_lastMouse;

  QWidget* m_labelOverlay = nullptr;
  std::unique_ptr<QOpenGLShaderProgram> m_sceneProgram;
  std::unique_ptr<QOpenGLShaderProgram> m_gazeDepthProgram;
  std::unique_ptr<QOpenGLFramebufferObject> m_gazeTarget;
  std::vector<Drawable> m_objects;
  std::unique_ptr<GpuMesh> m_gripper;
  std::unique_ptr<GpuMesh> m_overlay;
  std::unique_ptr<GpuMesh> m_boxEdges;
  QMatrix4x4 m_gazeViewProjection;
};

}  // namespace intentscope::widgets
