#include "widgets/sceneview/scene_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <QColor>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QLocale>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLShaderProgram>
#include <QOpenGLWidget>
#include <QOpenGLWindow>
#include <QResizeEvent>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>

#include "widgets/playback/trial_time.h"
#include "widgets/sceneview/framing.h"
#include "widgets/sceneview/gpu_mesh.h"
#include "widgets/sceneview/ribbon.h"

namespace intentscope::widgets {
namespace {

constexpr float kFootprintDegrees = 1.0f;  // SPEC §4: σ = 1°
constexpr int kGazeTargetSize = 128;       // texels across the eye's 4° field
constexpr float kGazeFieldDegrees = 4.0f;
constexpr float kMissDistance = 1.5f;  // drawn length of a gaze that hits nothing, m
const QColor kBackground(41, 44, 52);
// Gaze colours are outside the scene's palette (tab10 objects, brown table,
// grey grippers), so the ray and its footprint stay visible on every object.
const QColor kGazeColor(255, 255, 255);
const QColor kInvalidGazeColor(150, 150, 150);
constexpr float kInvalidGazeLength = 0.5f;  // m, drawn along the held direction
constexpr float kInvalidGazeDash = 0.015f;  // m, dash and gap
const QColor kAoiColor(46, 204, 64);
const QColor kTargetPathColor(214, 51, 198);
const QColor kPredictedHandColor(0, 200, 255);
constexpr float kOrbitFov = 45.0f;  // degrees, vertical
constexpr float kEyeFovMin = 45.0f, kEyeFovMax = 110.0f;
constexpr float kFramingFill = 0.9f;       // of the view's half-extents
constexpr std::size_t kEyeFovStride = 12;  // frames between the eye poses the field of view is fitted to

QVector3D toQt(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

QVector4D rgba(const QColor& c, float alpha = 1.0f) {
  return {static_cast<float>(c.redF()), static_cast<float>(c.greenF()), static_cast<float>(c.blueF()), alpha};
}

QColor objectColor(const scene::SceneObject& object) {
  const QColor c(QString::fromStdString(object.color));
  return c.isValid() ? c : QColor(170, 170, 170);
}

Mesh shapeMesh(const scene::Shape& shape) {
  const QVector3D size(static_cast<float>(shape.size.x()), static_cast<float>(shape.size.y()),
                       static_cast<float>(shape.size.z()));
  if (shape.type == scene::ShapeType::kCylinder) return makeCylinder(0.5f * size.x(), size.z());
  return makeBox(size);
}

/// The twelve edges of a unit cube centred at the origin, as GL_LINES.
Mesh cubeEdges() {
  Mesh mesh;
  for (int corner = 0; corner < 8; ++corner) {
    mesh.positions.emplace_back(corner & 1 ? 0.5f : -0.5f, corner & 2 ? 0.5f : -0.5f, corner & 4 ? 0.5f : -0.5f);
    mesh.normals.emplace_back(0, 0, 1);
  }
  for (std::uint32_t a = 0; a < 8; ++a)
    for (std::uint32_t bit : {1u, 2u, 4u})
      if ((a & bit) == 0) mesh.indices.insert(mesh.indices.end(), {a, a | bit});
  return mesh;
}

}  // namespace

/// The GL surface inside the view, a QOpenGLWidget or a QOpenGLWindow
/// (GlHost): it forwards everything to the view.
template <typename Base>
class SceneSurface : public Base {
 public:
  explicit SceneSurface(SceneView* view) : m_view(view) {}
  void detach() { m_view = nullptr; }

 protected:
  void initializeGL() override {
    if (m_view != nullptr) m_view->initializeGl();
  }
  void paintGL() override {
    if (m_view != nullptr) m_view->paintGl();
  }
  void mousePressEvent(QMouseEvent* event) override {
    if (m_view != nullptr) m_view->pressed(event);
  }
  void mouseMoveEvent(QMouseEvent* event) override {
    if (m_view != nullptr) m_view->dragged(event);
  }
  void wheelEvent(QWheelEvent* event) override {
    if (m_view != nullptr) m_view->wheeled(event);
  }

 private:
  SceneView* m_view;
};

SceneView::SceneView(QWidget* parent, GlHost host) : QWidget(parent), m_host(resolveGlHost(host)) {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  // No multisampling: on software rasterizers (llvmpipe under Xvfb) 4× MSAA
  // costs most of the frame time; the replay must hold 30 fps there.
  format.setSamples(0);
  if (m_host == GlHost::kWidget) {
    auto* widget = new SceneSurface<QOpenGLWidget>(this);
    widget->setFormat(format);
    connect(widget, &QOpenGLWidget::frameSwapped, this, &SceneView::frameSwapped);
    m_widget = widget;
    m_container = widget;
  } else if (m_host == GlHost::kNativeWindow) {
    auto* window = new SceneSurface<QOpenGLWindow>(this);
    window->setFormat(format);
    connect(window, &QOpenGLWindow::frameSwapped, this, &SceneView::frameSwapped);
    m_window = window;
    m_container = QWidget::createWindowContainer(window, this);
  } else {
    // No OpenGL at all: the problem named in the view's place, and reported
    // (the dialog) once the window is connected to the view.
    const QString problem = tr("OpenGL: cannot create a context for the 3D view");
    auto* label = new QLabel(problem, this);
    label->setAlignment(Qt::AlignCenter);
    label->setWordWrap(true);
    m_container = label;
    QTimer::singleShot(0, this, [this, problem] { fail(problem); });
  }
  m_container->setObjectName("sceneSurface");
  m_container->setFocusPolicy(Qt::ClickFocus);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_container);
  setMinimumSize(320, 240);
  try {
    m_gripperMesh = builtinGripperMesh();
  } catch (const MeshError&) {
    // Only a broken build lacks the compiled-in resource; a box keeps the view usable.
    m_gripperMesh = makeBox({0.08f, 0.08f, 0.14f});
  }
}

SceneView::~SceneView() {
  // The surface (a child) outlives this destructor: release now, and let
  // neither it nor aboutToBeDestroyed reach a half-destroyed view.
  if (m_widget != nullptr) static_cast<SceneSurface<QOpenGLWidget>*>(m_widget)->detach();
  if (m_window != nullptr) static_cast<SceneSurface<QOpenGLWindow>*>(m_window)->detach();
  if (QOpenGLContext* context = glContext()) {
    disconnect(context, &QOpenGLContext::aboutToBeDestroyed, this, nullptr);
    makeCurrent();
    releaseGl();
    doneCurrent();
  }
}

void SceneView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (m_widget == nullptr) return;
  // A QOpenGLWidget whose context cannot be made only warns and never calls
  // initializeGL (a QOpenGLWindow calls it with the dead context, and
  // initializeGl reports that): report it the same way, in time.
  QTimer::singleShot(2000, this, [this] {
    if (m_glReady || m_glFailed || !isVisible()) return;
    if (m_widget->context() == nullptr || !m_widget->context()->isValid())
      fail(tr("OpenGL: cannot create a context for the 3D view"));
  });
}

void SceneView::makeCurrent() {
  if (m_widget != nullptr) m_widget->makeCurrent();
  if (m_window != nullptr) m_window->makeCurrent();
}

void SceneView::doneCurrent() {
  if (m_widget != nullptr) m_widget->doneCurrent();
  if (m_window != nullptr) m_window->doneCurrent();
}

QOpenGLContext* SceneView::glContext() const {
  if (m_widget != nullptr) return m_widget->context();
  return m_window != nullptr ? m_window->context() : nullptr;
}

qreal SceneView::glPixelRatio() const {
  if (m_widget != nullptr) return m_widget->devicePixelRatioF();
  return m_window != nullptr ? m_window->devicePixelRatio() : devicePixelRatioF();
}

void SceneView::setStudy(std::shared_ptr<const study::Study> study) {
  m_study = std::move(study);
  m_trial = nullptr;
  m_frame = 0;
  m_time = 0.0;
  m_aoi.reset();
  m_motion = {};
  m_sceneDirty = true;
  m_autoFrame = true;
  updateTrialGeometry();
  updateFraming();
  refresh();
}

void SceneView::setTrial(const study::Trial* trial) {
  m_trial = trial;
  m_aoi.reset();
  m_motion = {};
  updateTrialGeometry();
  updateFraming();
  setTime(trial != nullptr && trial->FrameCount() > 0 ? trial->time.front() : 0.0);
}

void SceneView::setTime(double seconds) {
  m_time = seconds;
  m_frame = m_trial != nullptr ? frameAtTime(*m_trial, seconds) : 0;
  refresh();
}

void SceneView::setGripperMesh(Mesh mesh) {
  m_gripperMesh = std::move(mesh);
  m_gripperDirty = true;
  refresh();
}

void SceneView::setAoiHighlight(std::optional<AoiHighlight> highlight) {
  m_aoi = highlight;
  refresh();
}

void SceneView::setMotionOverlay(MotionOverlay overlay) {
  m_motion = std::move(overlay);
  refresh();
}

void SceneView::setCameraMode(CameraMode mode) {
  m_cameraMode = mode;
  refresh();
}

void SceneView::refresh() {
  if (m_widget != nullptr) m_widget->update();
  if (m_window != nullptr) m_window->update();
}

void SceneView::resetCamera() {
  m_camera.reset();
  frameAll();
}

void SceneView::frameAll() {
  m_autoFrame = true;
  updateFraming();
  refresh();
}

void SceneView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  updateFraming();
}

void SceneView::updateTrialGeometry() {
  m_framingPoints.clear();
  m_eyePoints.clear();
  m_eyeElevation = 0.0f;
  if (!m_study) return;
  m_framingPoints = framingPoints(m_study->scene, m_trial, FramingSet::kAll);
  m_eyePoints = framingPoints(m_study->scene, m_trial, FramingSet::kTableObjects);
  if (m_trial != nullptr && m_trial->FrameCount() > 0 && m_trial->head.size() == m_trial->FrameCount())
    m_eyeElevation = eyeElevationInHead(m_study->scene, *m_trial);
}

void SceneView::updateFraming() {
  if (width() <= 0 || height() <= 0) return;
  const float aspect = static_cast<float>(width()) / static_cast<float>(height());
  if (m_autoFrame) m_camera.frame(m_framingPoints, kOrbitFov, aspect, kFramingFill);
  std::vector<QMatrix4x4> eyes;
  if (m_trial != nullptr && m_trial->head.size() == m_trial->FrameCount())
    for (std::size_t f = 0; f < m_trial->FrameCount(); f += kEyeFovStride)
      eyes.push_back(eyePoseAt(*m_trial, f, m_eyeElevation).view());
  m_eyeFov = fittingVerticalFov(m_eyePoints, eyes, aspect, kFramingFill, kEyeFovMin, kEyeFovMax);
}

void SceneView::fail(const QString& message) {
  m_glReady = false;
  if (m_glFailed) return;
  m_glFailed = true;
  m_glError = message;
  emit glFailed(message);
}

void SceneView::initializeGl() {
  // A surface whose context could not be made still calls this (a
  // QOpenGLWindow does): its format() is only the one asked for, and GL
  // functions cannot be resolved without a current context.
  QOpenGLContext* context = glContext();
  if (context == nullptr || !context->isValid() || QOpenGLContext::currentContext() != context) {
    fail(tr("OpenGL: cannot create a context for the 3D view"));
    return;
  }
  const QSurfaceFormat actual = context->format();
  const bool core33 = actual.version() >= qMakePair(3, 3) && initializeOpenGLFunctions();
  if (!core33) {
    fail(tr("OpenGL 3.3 core is not available (got %1.%2)").arg(actual.majorVersion()).arg(actual.minorVersion()));
    return;
  }
  connect(glContext(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    releaseGl();
    doneCurrent();
  });
  if (!buildPrograms()) return;
  QOpenGLFramebufferObjectFormat gazeFormat;
  gazeFormat.setAttachment(QOpenGLFramebufferObject::Depth);
  gazeFormat.setInternalTextureFormat(GL_R32F);
  m_gazeTarget = std::make_unique<QOpenGLFramebufferObject>(kGazeTargetSize, kGazeTargetSize, gazeFormat);
  if (!m_gazeTarget->isValid()) {
    fail(tr("OpenGL: cannot create the gaze footprint buffer (GL_R32F)"));
    return;
  }
  m_overlay = std::make_unique<GpuMesh>();
  m_boxEdges = std::make_unique<GpuMesh>();
  m_boxEdges->upload(*this, cubeEdges());
  m_labels.create(*this);
  m_sceneDirty = true;
  m_gripperDirty = true;
  m_glReady = true;
}

bool SceneView::buildPrograms() {
  m_sceneProgram = std::make_unique<QOpenGLShaderProgram>();
  m_gazeDepthProgram = std::make_unique<QOpenGLShaderProgram>();
  const auto build = [this](QOpenGLShaderProgram& program, const QString& fragment) {
    if (!program.addShaderFromSourceFile(QOpenGLShader::Vertex, ":/shaders/scene.vert") ||
        !program.addShaderFromSourceFile(QOpenGLShader::Fragment, fragment) || !program.link()) {
      fail(tr("OpenGL: shader %1 failed to build: %2").arg(fragment, program.log()));
      return false;
    }
    return true;
  };
  return build(*m_sceneProgram, ":/shaders/scene.frag") && build(*m_gazeDepthProgram, ":/shaders/gaze_depth.frag");
}

void SceneView::releaseGl() {
  for (Drawable& d : m_objects) d.mesh->destroy();
  m_objects.clear();
  if (m_gripper) m_gripper->destroy();
  if (m_overlay) m_overlay->destroy();
  if (m_boxEdges) m_boxEdges->destroy();
  m_gripper.reset();
  m_overlay.reset();
  m_boxEdges.reset();
  m_gazeTarget.reset();
  m_labels.destroy(*this);
  m_sceneProgram.reset();
  m_gazeDepthProgram.reset();
  m_glReady = false;
}

void SceneView::rebuildSceneMeshes() {
  for (Drawable& d : m_objects) d.mesh->destroy();
  m_objects.clear();
  if (m_study) {
    const scene::Scene& scene = m_study->scene;
    for (std::size_t i = 0; i < scene.size(); ++i) {
      if (scene.object(i).kind == scene::ObjectKind::kHand) continue;
      Drawable d{i, std::make_unique<GpuMesh>()};
      d.mesh->upload(*this, shapeMesh(scene.object(i).shape));
      m_objects.push_back(std::move(d));
    }
    // Occluders (the table) last: the objects standing on them fill the depth
    // buffer first, so the table's hidden fragments are never shaded.
    std::stable_partition(m_objects.begin(), m_objects.end(), [&](const Drawable& d) {
      return scene.object(d.sceneIndex).kind != scene::ObjectKind::kOccluder;
    });
  }
  m_sceneDirty = false;
}

void SceneView::uploadGripper() {
  if (!m_gripper) m_gripper = std::make_unique<GpuMesh>();
  m_gripper->upload(*this, m_gripperMesh);
  m_gripperDirty = false;
}

QMatrix4x4 SceneView::objectTransform(std::size_t index, bool* tracked) const {
  return objectPoseAt(m_study->scene, m_trial, m_frame, index, tracked);
}

const study::GazeSample* SceneView::gazeSample() const {
  if (m_trial == nullptr || m_frame >= m_trial->gaze.size()) return nullptr;
  return &m_trial->gaze[m_frame];
}

const study::GazeSample* SceneView::currentGaze() const {
  const study::GazeSample* gaze = gazeSample();
  return gaze != nullptr && gaze->valid ? gaze : nullptr;
}

QMatrix4x4 SceneView::viewProjection() const {
  QVector3D cameraPosition;
  return projection() * viewMatrix(&cameraPosition);
}

std::optional<QPointF> SceneView::project(const QVector3D& world) const {
  const QVector4D clip = viewProjection() * QVector4D(world, 1.0f);
  if (clip.w() <= 1e-4f) return std::nullopt;
  const QVector3D ndc = clip.toVector3DAffine();
  if (std::abs(ndc.x()) > 1.2f || std::abs(ndc.y()) > 1.2f) return std::nullopt;
  return QPointF((ndc.x() * 0.5 + 0.5) * width(), (0.5 - ndc.y() * 0.5) * height());
}

QMatrix4x4 SceneView::viewMatrix(QVector3D* cameraPosition) const {
  if (m_cameraMode == CameraMode::kParticipantEye && m_trial != nullptr && m_frame < m_trial->head.size()) {
    // The head moves and turns the view; the eyes' mean elevation tilts it down.
    const EyePose eye = eyePoseAt(*m_trial, m_frame, m_eyeElevation);
    *cameraPosition = eye.eye;
    return eye.view();
  }
  *cameraPosition = m_camera.position();
  return m_camera.view();
}

QMatrix4x4 SceneView::projection() const {
  QMatrix4x4 projection;
  const float aspect = height() > 0 ? static_cast<float>(width()) / static_cast<float>(height()) : 1.0f;
  const bool eye = m_cameraMode == CameraMode::kParticipantEye && m_trial != nullptr && m_frame < m_trial->head.size();
  projection.perspective(eye ? m_eyeFov : kOrbitFov, aspect, 0.01f, 20.0f);
  return projection;
}

float SceneView::renderGazeDistance() {
  const study::GazeSample* gaze = currentGaze();
  if (gaze == nullptr) return 0.0f;
  const QVector3D origin = toQt(gaze->origin);
  const QVector3D direction = toQt(gaze->direction).normalized();
  const QVector3D up = std::abs(direction.z()) > 0.95f ? QVector3D(0, 1, 0) : QVector3D(0, 0, 1);
  QMatrix4x4 view, lens;
  view.lookAt(origin, origin + direction, up);
  lens.perspective(kGazeFieldDegrees, 1.0f, 0.01f, 20.0f);
  m_gazeViewProjection = lens * view;

  m_gazeTarget->bind();
  glViewport(0, 0, kGazeTargetSize, kGazeTargetSize);
  const GLfloat far[] = {100.0f, 100.0f, 100.0f, 100.0f};
  glClearBufferfv(GL_COLOR, 0, far);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_BLEND);
  m_gazeDepthProgram->bind();
  m_gazeDepthProgram->setUniformValue("uViewProjection", m_gazeViewProjection);
  m_gazeDepthProgram->setUniformValue("uGazeOrigin", origin);
  drawSolids(*m_gazeDepthProgram, false);
  // The texel on the gaze axis holds the distance to the first surface hit.
  GLfloat centre = 100.0f;
  glReadPixels(kGazeTargetSize / 2, kGazeTargetSize / 2, 1, 1, GL_RED, GL_FLOAT, &centre);
  glBindFramebuffer(GL_FRAMEBUFFER, m_target);
  return centre < 99.0f ? centre : kMissDistance;
}

void SceneView::drawSolids(QOpenGLShaderProgram& program, bool transparentPass) {
  const scene::Scene& scene = m_study->scene;
  // The primitives are closed and wound outwards: culling their back faces
  // halves the fragments a software rasterizer shades. User meshes are not
  // trusted to be wound consistently.
  glEnable(GL_CULL_FACE);
  for (const Drawable& d : m_objects) {
    if (transparentPass) continue;
    const QMatrix4x4 model = objectTransform(d.sceneIndex, nullptr);
    program.setUniformValue("uModel", model);
    program.setUniformValue("uNormalMatrix", model.normalMatrix());
    program.setUniformValue("uColor", rgba(objectColor(scene.object(d.sceneIndex))));
    d.mesh->draw(*this);
  }
  glDisable(GL_CULL_FACE);
  for (Hand hand : kBothHands) {
    const auto index = scene.HandIndex(hand);
    if (!index || !m_gripper) continue;
    bool tracked = true;
    const QMatrix4x4 model = objectTransform(*index, &tracked);
    // Untracked grippers are drawn faded in the transparent pass.
    if (transparentPass == tracked) continue;
    program.setUniformValue("uModel", model);
    program.setUniformValue("uNormalMatrix", model.normalMatrix());
    program.setUniformValue("uColor", rgba(objectColor(scene.object(*index)), tracked ? 1.0f : 0.3f));
    m_gripper->draw(*this);
  }
}

void SceneView::paintGl() {
  if (!m_glReady) return;
  const qreal dpr = glPixelRatio();
  const GLuint target =
      m_widget != nullptr ? m_widget->defaultFramebufferObject() : m_window->defaultFramebufferObject();
  renderFrame(target, (QSizeF(size()) * dpr).toSize());
}

QImage SceneView::grabFramebuffer() {
  const qreal dpr = glPixelRatio();
  QImage image = renderImage((QSizeF(size()) * dpr).toSize().width());
  image.setDevicePixelRatio(dpr);
  return image;
}

QImage SceneView::renderImage(int widthPx) {
  // The first frame may still be on its way (the window initializes when exposed).
  QElapsedTimer timer;
  timer.start();
  while (!m_glReady && !m_glFailed && isVisible() && timer.elapsed() < 5000)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  if (!m_glReady || widthPx < 1 || width() < 1) return {};
  // The camera's aspect is the view's: the image keeps it, so what is
  // exported is what the view frames.
  const QSize pixels(widthPx,
                     std::max(1, static_cast<int>(std::lround(static_cast<double>(widthPx) * height() / width()))));
  makeCurrent();
  QOpenGLFramebufferObject target(pixels, QOpenGLFramebufferObject::CombinedDepthStencil);
  if (!target.isValid()) {
    doneCurrent();
    return {};
  }
  renderFrame(target.handle(), pixels);
  QImage image = target.toImage();
  doneCurrent();
  return image;
}

void SceneView::renderFrame(GLuint target, const QSize& pixels) {
  m_target = target;
  if (m_sceneDirty) rebuildSceneMeshes();
  if (m_gripperDirty) uploadGripper();

  float gazeDistance = 0.0f;
  if (m_study) gazeDistance = renderGazeDistance();

  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(0, 0, pixels.width(), pixels.height());
  glClearColor(static_cast<float>(kBackground.redF()), static_cast<float>(kBackground.greenF()),
               static_cast<float>(kBackground.blueF()), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  if (!m_study) return;

  QVector3D cameraPosition;
  const QMatrix4x4 viewProjection = projection() * viewMatrix(&cameraPosition);
  const study::GazeSample* gaze = currentGaze();
  QOpenGLShaderProgram& program = *m_sceneProgram;
  program.bind();
  program.setUniformValue("uViewProjection", viewProjection);
  program.setUniformValue("uCameraPosition", cameraPosition);
  program.setUniformValue("uLightDirection", QVector3D(0.3f, -0.5f, 0.8f).normalized());
  program.setUniformValue("uLit", true);
  program.setUniformValue("uGazeValid", gaze != nullptr);
  if (gaze != nullptr) {
    program.setUniformValue("uGazeOrigin", toQt(gaze->origin));
    program.setUniformValue("uGazeDirection", toQt(gaze->direction).normalized());
    program.setUniformValue("uFootprintCos",
                            static_cast<float>(std::cos(kFootprintDegrees * std::numbers::pi / 180.0)));
    program.setUniformValue("uGazeViewProjection", m_gazeViewProjection);
    program.setUniformValue("uFootprintColor", rgba(kGazeColor, 0.8f));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m_gazeTarget->texture());
    program.setUniformValue("uGazeDistance", 0);
  }
  glDisable(GL_BLEND);
  drawSolids(program, false);
  glEnable(GL_BLEND);
  // Colour blends with alpha; the framebuffer's alpha stays 1. Images of the
  // frame are premultiplied RGBA (grabFramebuffer's; the former QOpenGLWidget
  // was composed as one), so an overlay that lowered alpha below a channel's
  // value (0.9 alpha over a bright surface) wrapped that channel: the yellow
  // gaze ray turned green over orange and brown.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  drawSolids(program, true);
  program.setUniformValue("uGazeValid", false);
  drawOverlays(viewProjection, cameraPosition, gazeDistance);
  program.release();
  m_labels.draw(*this, labels(), size(), static_cast<qreal>(pixels.width()) / std::max(1, width()));
}

void SceneView::drawOverlays(const QMatrix4x4& viewProjection, const QVector3D& cameraPosition, float gazeDistance) {
  (void)viewProjection;
  QOpenGLShaderProgram& program = *m_sceneProgram;
  program.setUniformValue("uLit", false);
  program.setUniformValue("uModel", QMatrix4x4());
  program.setUniformValue("uNormalMatrix", QMatrix3x3());

  const auto drawRibbons = [&](const std::vector<std::vector<QVector3D>>& paths, const std::vector<float>& widths,
                               const QColor& color, float alpha = 0.9f) {
    Mesh ribbons;
    for (std::size_t i = 0; i < paths.size(); ++i) appendRibbon(ribbons, paths[i], widths[i], cameraPosition);
    if (ribbons.empty()) return;
    m_overlay->upload(*this, ribbons, true);
    program.setUniformValue("uColor", rgba(color, alpha));
    m_overlay->draw(*this);
  };

  if (const study::GazeSample* gaze = gazeSample(); gaze != nullptr) {
    const QVector3D origin = toQt(gaze->origin);
    const QVector3D direction = toQt(gaze->direction).normalized();
    // Start a little ahead of the eye so the participant's-eye view is not filled by it.
    if (gaze->valid && gazeDistance > 0.0f) {
      drawRibbons({{origin + 0.05f * direction, origin + gazeDistance * direction}}, {0.003f}, kGazeColor, 1.0f);
    } else if (!gaze->valid) {
      // Invalid (blink, tracker loss): the held direction, dashed and grey, with no footprint.
      std::vector<std::vector<QVector3D>> dashes;
      for (float from = 0.05f; from < kInvalidGazeLength; from += 2.0f * kInvalidGazeDash)
        dashes.push_back({origin + from * direction, origin + (from + kInvalidGazeDash) * direction});
      drawRibbons(dashes, std::vector<float>(dashes.size(), 0.003f), kInvalidGazeColor, 1.0f);
    }
  }
  for (const TargetPath& target : m_motion.targets) {
    // Width ∝ TPA (the paper's Fig. 2), opacity too, nothing below kMinDrawnTpa:
    // the targets the hand is not heading for recede.
    const float opacity = targetPathOpacity(target.tpa);
    if (opacity <= 0.0f) continue;
    drawRibbons({target.points}, {0.013f * static_cast<float>(std::clamp(target.tpa, 0.0, 1.0))}, kTargetPathColor,
                opacity);
  }
  if (!m_motion.predictedHand.empty()) drawRibbons({m_motion.predictedHand}, {0.006f}, kPredictedHandColor);

  if (m_aoi && m_aoi->sceneIndex < m_study->scene.size()) {
    const scene::SceneObject& object = m_study->scene.object(m_aoi->sceneIndex);
    QMatrix4x4 model = objectTransform(m_aoi->sceneIndex, nullptr);
    const Eigen::Vector3d size = object.shape.size;
    model.scale(static_cast<float>(size.x()) + 0.004f, static_cast<float>(size.y()) + 0.004f,
                static_cast<float>(size.z()) + 0.004f);
    program.setUniformValue("uModel", model);
    program.setUniformValue("uColor", rgba(kAoiColor));
    glDisable(GL_DEPTH_TEST);
    m_boxEdges->draw(*this, GL_LINES);
    glEnable(GL_DEPTH_TEST);
  }
}

std::vector<SceneLabel> SceneView::labels() const {
  if (!m_study) return {};
  const scene::Scene& scene = m_study->scene;
  std::vector<LabelRequest> requests;
  const QLocale locale;  // decimals as everywhere else in the window
  if (m_trial != nullptr) {
    const study::GazeSample* gaze = gazeSample();
    const SceneLabel line{
        tr("%1   t = %2 s   frame %3%4%5")
            .arg(QString::fromStdString(m_trial->info.id))
            .arg(locale.toString(m_time, 'f', 3))
            .arg(m_frame)
            .arg(gaze != nullptr && !gaze->valid ? tr("   gaze invalid") : QString())
            .arg(m_cameraMode == CameraMode::kParticipantEye ? tr("   (participant's eye)") : QString()),
        QPointF(10, 20), QColor(220, 220, 220)};
    requests.push_back({line, {line.baseline}});
  }
  // Candidate baselines around the point 2 cm above an object's top: centred
  // above it, one and two lines higher, to its right, to its left.
  const auto around = [&](std::size_t index, const SceneLabel& label) -> std::vector<QPointF> {
    const float half = 0.5f * static_cast<float>(scene.object(index).shape.height());
    const auto at = project(objectTransform(index, nullptr).map(QVector3D(0, 0, half + 0.02f)));
    if (!at) return {};
    const QRectF box = labelBounds({label.text, QPointF(0, 0), label.color, label.bold});
    const qreal x = at->x() - 0.5 * box.width() - box.left(), y = at->y();
    const qreal line = box.height();
    return {{x, y},
            {x, y - line},
            {x, y - 2 * line},
            {at->x() + 8 - box.left(), y + 0.5 * line},
            {at->x() - 8 - box.right(), y + 0.5 * line}};
  };
  std::optional<LabelRequest> aoi;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const scene::SceneObject& object = scene.object(i);
    if (m_aoi && m_aoi->sceneIndex == i) {
      // The winning AOI's id (or a gripper's, which has none) becomes the AOI
      // label, placed last so that it never covers another object's id.
      // A gripper is named as the timelines name it, not by its scene id.
      const QString name = !object.hand                  ? QString::fromStdString(object.id)
                           : *object.hand == Hand::kLeft ? tr("left hand")
                                                         : tr("right hand");
      const SceneLabel label{
          tr("AOI %1 %2").arg(name).arg(locale.toString(m_aoi->probability, 'f', 2)), {}, kAoiColor, true};
      if (auto baselines = around(i, label); !baselines.empty()) aoi = LabelRequest{label, std::move(baselines)};
      continue;
    }
    if (object.kind != scene::ObjectKind::kPickable && object.kind != scene::ObjectKind::kPlaceable) continue;
    const SceneLabel label{QString::fromStdString(object.id), {}, Qt::white};
    if (auto baselines = around(i, label); !baselines.empty()) requests.push_back({label, std::move(baselines)});
  }
  if (aoi) requests.push_back(std::move(*aoi));
  return placeLabels(requests, QRectF(QPointF(0, 0), QSizeF(size())));
}

void SceneView::pressed(QMouseEvent* event) { m_lastMouse = event->position().toPoint(); }

void SceneView::dragged(QMouseEvent* event) {
  const QPoint now = event->position().toPoint();
  const QPoint delta = now - m_lastMouse;
  m_lastMouse = now;
  if (m_cameraMode != CameraMode::kOrbit) return;
  if (event->buttons() & Qt::LeftButton) {
    m_camera.orbit(static_cast<float>(delta.x()), static_cast<float>(delta.y()));
  } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    // Pixels per metre at the target for the orbit view's field of view.
    const float pixelsPerMetre =
        static_cast<float>(height()) /
        (2.0f * m_camera.distance() * std::tan(0.5f * kOrbitFov * std::numbers::pi_v<float> / 180.0f));
    m_camera.pan(static_cast<float>(delta.x()), static_cast<float>(delta.y()), pixelsPerMetre);
    m_autoFrame = false;  // the user chose what to see
  } else {
    return;
  }
  refresh();
}

void SceneView::wheeled(QWheelEvent* event) {
  if (m_cameraMode != CameraMode::kOrbit) return;
  m_camera.zoom(static_cast<float>(event->angleDelta().y()));
  m_autoFrame = false;
  refresh();
}

}  // namespace intentscope::widgets
