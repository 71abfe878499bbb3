#include "sketchcanvas.h"

#include "document.h"
#include "gl/shaders.h"
#include "scenegeometry.h"
#include "skeleton/skinning.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <algorithm>
#include <chrono>

namespace linea {

namespace {
constexpr double kStrokeWidthPx = 3.0;
constexpr double kWheelStep = 120.0; // one notch of angleDelta()
Vec2 toVec2(const QPointF &p)
{
    return {p.x(), p.y()};
}
} // namespace

SketchCanvas::SketchCanvas(Document *document, QWidget *parent) : QOpenGLWidget(parent), mDocument(document)
{
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    mOrbit.setPreset(ViewPreset::ThreeQuarter);
    mTransitionTicks.setInterval(15);
    connect(&mTransitionTicks, &QTimer::timeout, this, qOverload<>(&QWidget::update));
    connect(mDocument, &Document::characterChanged, this, &SketchCanvas::onCharacterChanged);
    connect(mDocument, &Document::poseChanged, this, &SketchCanvas::onPoseChanged);
    onCharacterChanged();
}

SketchCanvas::~SketchCanvas()
{
    if (!mGlReady)
        return;
    makeCurrent();
    releaseGl();
    doneCurrent();
}

Viewport SketchCanvas::viewport() const
{
    return {static_cast<double>(std::max(width(), 1)), static_cast<double>(std::max(height(), 1))};
}

void SketchCanvas::setOrbitCamera(const OrbitCamera &orbit, bool animate)
{
    mNeedsFraming = false; // an explicit view wins over the automatic first framing
    if (animate) {
        mTransition.start(mOrbit, orbit);
        mTransitionClock.start();
        mTransitionTicks.start();
        update();
        return;
    }
    mTransition.stop();
    moveCamera(orbit);
}

void SketchCanvas::moveCamera(const OrbitCamera &orbit)
{
    mOrbit = orbit;
    emit cameraChanged();
    update();
}

void SketchCanvas::setViewPreset(ViewPreset preset)
{
    OrbitCamera to = mTransition.isActive() ? mTransition.destination() : mOrbit;
    to.setPreset(preset);
    setOrbitCamera(framedCamera(to), true);
}

void SketchCanvas::frameCharacter()
{
    setOrbitCamera(framedCamera(mTransition.isActive() ? mTransition.destination() : mOrbit), true);
}

OrbitCamera SketchCanvas::framedCamera(const OrbitCamera &from) const
{
    OrbitCamera to = from;
    if (const Character *character = mDocument->character())
        to.frame(characterBounds(*character, mDocument->pose()), viewport());
    return to;
}

void SketchCanvas::onCharacterChanged()
{
    mMeshDirty = true;
    mNeedsFraming = true;
    onPoseChanged();
}

void SketchCanvas::onPoseChanged()
{
    mPoseDirty = true;
    const Character *character = mDocument->character();
    if (!character) {
        mSkinning.clear();
        mGround.setShadow({});
        update();
        return;
    }
    // Everything the frame needs from the pose is computed here, on the CPU, with core's FK.
    mSkinning = skinningTransforms(character->skeleton, mDocument->pose());
    const Eigen::AlignedBox3d box = characterBounds(*character, mDocument->pose());
    const double margin = 0.45 * sceneUnit(character);
    const Vec4 area(box.center().x(), box.center().z(), box.sizes().x() / 2 + margin,
                    box.sizes().z() / 2 + margin);
    mGround.setShadow(
        contactShadowImage(contactShadowBones(*character, mDocument->pose(), shaders::kMaxShadowBones), area,
                           sceneUnit(character), shaders::kShadowImageSize));
    update();
}

void SketchCanvas::initializeGL()
{
    initializeOpenGLFunctions();
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &SketchCanvas::releaseGl);
    const bool ok = mBackground.initialize(this) && mMesh.initialize(this) && mGround.initialize(this) &&
                    mStrokeRenderer.initialize(this);
    if (!ok)
        qWarning("linea: the canvas could not build its shaders; it will stay empty");
    mGlReady = true;
    mMeshDirty = mPoseDirty = mStrokeDirty = true;
}

void SketchCanvas::releaseGl()
{
    if (!mGlReady)
        return;
    makeCurrent();
    mBackground.release();
    mMesh.release();
    mGround.release();
    mStrokeRenderer.release();
    mGlReady = false;
    doneCurrent();
}

void SketchCanvas::resizeGL(int, int)
{
    if (!mTransition.isActive())
        emit cameraChanged();
}

void SketchCanvas::uploadScene()
{
    const Character *character = mDocument->character();
    if (mMeshDirty && character)
        mMesh.setCharacter(*character);
    if (mPoseDirty && !mSkinning.empty())
        mMesh.setSkinning(mSkinning);
    if (mStrokeDirty)
        mStrokeRenderer.setTriangles(polylineTriangles(mStroke, kStrokeWidthPx));
    mMeshDirty = mPoseDirty = mStrokeDirty = false;
}

void SketchCanvas::advanceTransition()
{
    if (mNeedsFraming && mDocument->character()) {
        mNeedsFraming = false;
        mTransition.stop();
        mOrbit = framedCamera(mOrbit);
        emit cameraChanged();
    }
    if (!mTransition.isActive()) {
        mTransitionTicks.stop();
        return;
    }
    mOrbit = mTransition.at(static_cast<double>(mTransitionClock.elapsed()));
    emit cameraChanged();
    if (!mTransition.isActive())
        mTransitionTicks.stop();
}

RenderFrame SketchCanvas::renderFrame() const
{
    const Camera cam = mOrbit.camera();
    const Viewport vp = viewport();
    const double unit = sceneUnit(mDocument->character());
    const double zNear = std::max(0.02 * unit, mOrbit.distance * 0.01);
    const double zFar = mOrbit.distance + 40.0 * unit;
    const Mat4 viewProjection = projectionMatrix(cam, vp, zNear, zFar) * viewMatrix(cam);
    const ViewFrame fr = viewFrame(cam);
    const Vec3 back(-fr.forward.x(), 0.0, -fr.forward.z());

    RenderFrame frame;
    frame.viewProjection = viewProjection.cast<float>();
    frame.eye = cam.eye.cast<float>();
    frame.target = cam.target.cast<float>();
    // Lights ride with the camera so every view reads well: key from upper left, fill from right.
    frame.keyDir = (-0.55 * fr.right + 0.9 * Vec3::UnitY() + 0.6 * back).normalized().cast<float>();
    frame.fillDir = (0.8 * fr.right + 0.2 * Vec3::UnitY() + 0.3 * back).normalized().cast<float>();
    frame.unit = static_cast<float>(unit);
    frame.width = static_cast<float>(vp.width);
    frame.height = static_cast<float>(vp.height);
    return frame;
}

void SketchCanvas::drawScene()
{
    const RenderFrame frame = renderFrame();
    glViewport(0, 0, static_cast<GLsizei>(width() * devicePixelRatioF()),
               static_cast<GLsizei>(height() * devicePixelRatioF()));
    glClearColor(0.7f, 0.7f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    mBackground.draw();
    mMesh.draw(frame);
    mGround.draw(frame);
    mStrokeRenderer.draw(frame);
}

void SketchCanvas::paintGL()
{
    if (!mGlReady)
        return;
    const auto start = std::chrono::steady_clock::now();
    advanceTransition();
    uploadScene();
    drawScene();
    if (mFrameTiming) {
        glFinish();
        mLastFrameMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
}

void SketchCanvas::mousePressEvent(QMouseEvent *event)
{
    const bool alt = event->modifiers() & Qt::AltModifier;
    if (event->button() == Qt::RightButton || (event->button() == Qt::LeftButton && alt))
        mDrag = Drag::Orbit;
    else if (event->button() == Qt::MiddleButton)
        mDrag = Drag::Pan;
    else if (event->button() == Qt::LeftButton) {
        mDrag = Drag::Stroke;
        mStroke = {toVec2(event->position())};
        mStrokeDirty = true;
        update();
    }
    if (mDrag == Drag::Orbit || mDrag == Drag::Pan)
        mTransition.stop();
    mLastMouse = event->position();
}

void SketchCanvas::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF delta = event->position() - mLastMouse;
    mLastMouse = event->position();
    OrbitCamera orbit = mOrbit;
    switch (mDrag) {
    case Drag::Orbit:
        orbit.orbit(delta.x(), delta.y());
        moveCamera(orbit);
        break;
    case Drag::Pan:
        orbit.pan(toVec2(delta), viewport());
        moveCamera(orbit);
        break;
    case Drag::Stroke:
        mStroke.push_back(toVec2(event->position()));
        mStrokeDirty = true;
        update();
        break;
    case Drag::None:
        break;
    }
}

void SketchCanvas::mouseReleaseEvent(QMouseEvent *event)
{
    const bool drewStroke = mDrag == Drag::Stroke && event->button() == Qt::LeftButton;
    mDrag = Drag::None;
    if (!drewStroke || mStroke.size() < 2)
        return;
    Stroke stroke;
    stroke.kind = (event->modifiers() & Qt::ShiftModifier) ? StrokeKind::Secondary : StrokeKind::LineOfAction;
    stroke.camera = camera();
    stroke.viewport = viewport();
    stroke.points = mStroke;
    if (const QString refused = mDocument->addStroke(std::move(stroke)); !refused.isEmpty())
        emit strokeRefused(refused);
}

void SketchCanvas::wheelEvent(QWheelEvent *event)
{
    mTransition.stop();
    OrbitCamera orbit = mOrbit;
    orbit.zoomTowards(toVec2(event->position()), event->angleDelta().y() / kWheelStep, viewport());
    moveCamera(orbit);
    event->accept();
}

} // namespace linea
