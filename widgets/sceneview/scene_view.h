#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <QMatrix4x4>
#include <QImage>
#include <QOpenGLFunctions_3_3_Core>
#include <QPoint>
#include <QPointF>
#include <QWidget>

#include "engine/study/study.h"
#include "widgets/sceneview/gl_host.h"
#include "widgets/sceneview/label_layer.h"
#include "widgets/sceneview/mesh.h"
#include "widgets/sceneview/orbit_camera.h"
#include "widgets/sceneview/scene_overlay.h"

class QMouseEvent;
class QOpenGLContext;
class QOpenGLFramebufferObject;
class QOpenGLShaderProgram;
class QOpenGLWidget;
class QOpenGLWindow;
class QResizeEvent;
class QShowEvent;
class QWheelEvent;

namespace intentscope::widgets {

class GpuMesh;
template <typename Base>
class SceneSurface;

/// The 3D replay view (SPEC §11): an OpenGL 3.3 core view drawing the
/// study's scene at one frame of one trial — table, cylinders and coasters in
/// their colours, both grippers as meshes, the gaze ray with its 1° footprint
/// on the first surface it meets (white; an invalid sample's held direction
/// dashed grey, without footprint), the winning AOI's bounding box with its
/// id and value, and the motion overlay (predicted hand path, splines ∝ TPA).
///
/// Mouse: left drag orbits, right or middle drag pans, wheel zooms. The orbit
/// camera frames the whole scene on open and on resize (frameAll); the
/// participant's-eye view follows the head and looks where the eyes rest.
///
/// The drawing happens in a QOpenGLWidget, or — on a software rasterizer,
/// where Qt's composition of a QOpenGLWidget with the whole main window
/// costs more than the scene — in a native OpenGL window (QOpenGLWindow)
/// embedded with QWidget::createWindowContainer, which presents only its own
/// pixels (GlHost, docs/GUI.md "3D view"). The labels are blitted over the
/// GL image (LabelLayer). GL resources are created when the surface first
/// initializes and released when its context is about to be destroyed;
/// meshes stay in CPU memory (Mesh) across contexts.
class SceneView : public QWidget, protected QOpenGLFunctions_3_3_Core {
  Q_OBJECT

 public:
  enum class CameraMode { kOrbit, kParticipantEye };

  explicit SceneView(QWidget* parent = nullptr, GlHost host = GlHost::kAuto);
  ~SceneView() override;

  /// The surface drawn into (resolveGlHost of the constructor's request).
  GlHost host() const { return m_host; }

  /// Whether the window obtained a 3.3 core context; false until the view is
  /// first shown, and false for good when the driver refused.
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
  std::optional<AoiHighlight> aoiHighlight() const { return m_aoi; }
  void setMotionOverlay(MotionOverlay overlay);
  const MotionOverlay& motionOverlay() const { return m_motion; }

  void setCameraMode(CameraMode mode);
  CameraMode cameraMode() const { return m_cameraMode; }
  OrbitCamera& camera() { return m_camera; }
  /// The default orbit direction (from behind and above the participant),
  /// framed as frameAll() does.
  void resetCamera();
  /// Frames the orbit camera on the table, the objects and both grippers
  /// over the whole trial (framingPoints, FramingSet::kAll) at its current
  /// direction, and keeps doing so on every new study, trial and resize until
  /// the user pans or zooms (autoFraming()). The participant's-eye view is
  /// framed by its field of view instead (eyeFieldOfView()).
  void frameAll();
  /// Whether the orbit camera is re-framed on a new trial and on resize.
  bool autoFraming() const { return m_autoFrame; }
  /// Vertical field of view of the participant's-eye view, degrees: the
  /// smallest in [45°, 110°] that holds every cylinder and coaster with its
  /// label in every frame of the trial (fittingVerticalFov).
  float eyeFieldOfView() const { return m_eyeFov; }

  /// Widget coordinates of a world point in the current camera, or nothing
  /// when it is behind the camera or well outside the view.
  std::optional<QPointF> project(const QVector3D& world) const;
  /// projection · view of the current camera (OpenGL clip coordinates).
  QMatrix4x4 viewProjection() const;
  /// The text labels of the current frame where they are drawn (view
  /// coordinates): the trial line in the corner, the id of every cylinder
  /// and coaster above it, and last the AOI label (`AOI a4 0.83`) in place
  /// of the winning AOI's id (above the gripper when a gripper wins); each
  /// moved aside where it would cover one placed before it (placeLabels).
  std::vector<SceneLabel> labels() const;

  /// Renders the current state (labels included) off screen and returns it;
  /// null before GL is ready. Waits up to 5 s for the first initialization.
  QImage grabFramebuffer();
  /// The same, `widthPx` wide at the view's aspect ratio (a figure's
  /// resolution; the labels scale with it). Null before GL is ready or when
  /// the size exceeds what the GL driver can render.
  QImage renderImage(int widthPx);
  /// The view's GL context made current / released (e.g. to glFinish).
  void makeCurrent();
  void doneCurrent();

 signals:
  /// Emitted once if no usable OpenGL 3.3 context could be created, or a
  /// shader failed to build; the message names the problem.
  void glFailed(const QString& message);
  /// A frame reached the screen.
  void frameSwapped();

 private:
  template <typename Base>
  friend class SceneSurface;
  struct Drawable {
    std::size_t sceneIndex = 0;
    std::unique_ptr<GpuMesh> mesh;
  };

  void showEvent(QShowEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  /// The framing points and the eye's aim of the current study and trial.
  void updateTrialGeometry();
  /// Re-frames the orbit camera (when auto-framing) and fits the eye's field
  /// of view to the current size.
  void updateFraming();
  void initializeGl();
  void paintGl();
  /// Draws the scene into framebuffer `target` of `pixels` size.
  void renderFrame(GLuint target, const QSize& pixels);
  void pressed(QMouseEvent* event);
  void dragged(QMouseEvent* event);
  void wheeled(QWheelEvent* event);
  void fail(const QString& message);
  void releaseGl();
  void rebuildSceneMeshes();
  void uploadGripper();
  bool buildPrograms();
  /// world_from_object of scene object `index` at the current frame.
  QMatrix4x4 objectTransform(std::size_t index, bool* tracked) const;
  QMatrix4x4 viewMatrix(QVector3D* cameraPosition) const;
  QMatrix4x4 projection() const;
  /// The gaze sample at the current frame (valid or not), or null.
  const study::GazeSample* gazeSample() const;
  /// The same when valid, else null.
  const study::GazeSample* currentGaze() const;
  /// update() for the GL image and the label overlay together.
  void refresh();
  float renderGazeDistance();
  void drawSolids(QOpenGLShaderProgram& program, bool transparentPass);
  void drawOverlays(const QMatrix4x4& viewProjection, const QVector3D& cameraPosition, float gazeDistance);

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
  bool m_autoFrame = true;
  std::vector<QVector3D> m_framingPoints;  ///< framingPoints(kAll) of the trial
  std::vector<QVector3D> m_eyePoints;      ///< framingPoints(kTableObjects) of the trial
  float m_eyeElevation = 0.0f;             ///< eyeElevationInHead of the trial, degrees
  float m_eyeFov = 60.0f;
  QPoint m_lastMouse;

  QOpenGLContext* glContext() const;
  qreal glPixelRatio() const;

  GlHost m_host = GlHost::kNativeWindow;
  QOpenGLWindow* m_window = nullptr;  ///< the native window (kNativeWindow), or null
  QOpenGLWidget* m_widget = nullptr;  ///< the widget (kWidget), or null
  QWidget* m_container = nullptr;     ///< what the layout holds: the window's container or the widget
  GLuint m_target = 0;                ///< framebuffer of the frame being drawn
  LabelLayer m_labels;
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
