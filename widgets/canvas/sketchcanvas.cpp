#include "canvas/sketchcanvas.h"

#include "canvas/canvasrenderer.h"
#include "canvas/canvaswindow.h"
#include "canvas/referenceimage.h"
#include "canvas/sketchtool.h"
#include "document.h"
#include "gl/shaders.h"
#include "view/canvasoverlay.h"
#include "view/scenegeometry.h"

#include "anim/keyframeops.h"
#include "skeleton/skinning.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>

namespace linea {

namespace {
constexpr double kWheelStep = 120.0; // one notch of angleDelta()
constexpr int kStillMs = 150;        // FXAA frames follow this long after the last motion
Vec2 toVec2(const QPointF &p)
{
    return {p.x(), p.y()};
}
} // namespace

SketchCanvas::SketchCanvas(Document *document, QWidget *parent)
    : QWidget(parent), mDocument(document), mCamera(document), mStroke(document),
      mWindow(new CanvasWindow(this)), mRenderer(std::make_unique<CanvasRenderer>())
{
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    setAttribute(Qt::WA_TabletTracking, false);
    setMouseTracking(true); // the joint under the cursor is what P pins
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    QWidget *container = QWidget::createWindowContainer(mWindow, this); // owns the window
    container->setFocusPolicy(Qt::NoFocus);
    layout->addWidget(container);
    mWindow->onInitialize = [this] { initializeGl(); };
    mWindow->onPaint = [this] { paintGl(); };
    connect(mWindow, &QOpenGLWindow::frameSwapped, this, &SketchCanvas::framePresented);

    mStillFrame.setSingleShot(true);
    mStillFrame.setInterval(kStillMs);
    connect(&mStillFrame, &QTimer::timeout, this, &SketchCanvas::requestFrame);
    connect(&mCamera, &CameraController::changed, this, [this] {
        markMotion();
        markOverlayDirty();
        emit cameraChanged();
    });
    connect(&mStroke, &StrokeController::strokeChanged, this, [this] {
        markMotion();
        markOverlayDirty();
    });
    connect(&mStroke, &StrokeController::shownPoseChanged, this, [this] {
        markMotion();
        mPoseDirty = true;
        markOverlayDirty();
    });
    connect(&mStroke, &StrokeController::refused, this, &SketchCanvas::strokeRefused);
    connect(mDocument, &Document::characterChanged, this, &SketchCanvas::onCharacterChanged);
    connect(mDocument, &Document::poseChanged, this, &SketchCanvas::onPoseChanged);
    connect(mDocument, &Document::projectChanged, this, &SketchCanvas::onProjectChanged);
    connect(mDocument, &Document::currentFrameChanged, this, &SketchCanvas::onProjectChanged);
    onCharacterChanged();
}

SketchCanvas::~SketchCanvas()
{
    // The container deletes the window (and its context) after this destructor.
    if (QOpenGLContext *gl = mWindow->context())
        disconnect(gl, nullptr, this, nullptr);
    releaseGl();
}

Viewport SketchCanvas::viewport() const
{
    return {static_cast<double>(std::max(width(), 1)), static_cast<double>(std::max(height(), 1))};
}

AaMode SketchCanvas::antialiasing() const
{
    return mRenderer->antialiasing();
}

void SketchCanvas::setFrameTiming(FrameTiming timing)
{
    mRenderer->setFrameTiming(timing);
}

const FrameTimes &SketchCanvas::lastFrameTimes() const
{
    return mRenderer->lastFrameTimes();
}

void SketchCanvas::setSketchTool(SketchTool *tool)
{
    if (mTool)
        disconnect(mTool, nullptr, this, nullptr);
    mTool = tool;
    mStroke.setSketchTool(tool);
    if (mTool)
        connect(mTool, &SketchTool::changed, this, &SketchCanvas::markOverlayDirty);
    markOverlayDirty();
}

void SketchCanvas::setShowLineOfAction(bool on)
{
    mShowLineOfAction = on;
    markOverlayDirty();
}

void SketchCanvas::setShowStrokeHistory(bool on)
{
    mShowHistory = on;
    markOverlayDirty();
}

void SketchCanvas::setOnionSkin(const OnionSkinSettings &settings)
{
    mOnion = settings;
    mOnion.before = std::clamp(mOnion.before, 0, OnionSkinSettings::kMaxFrames);
    mOnion.after = std::clamp(mOnion.after, 0, OnionSkinSettings::kMaxFrames);
    mOnion.opacity = std::clamp(mOnion.opacity, 0.0, 1.0);
    onProjectChanged();
}

void SketchCanvas::setOnionSkinEnabled(bool on)
{
    OnionSkinSettings s = mOnion;
    s.enabled = on;
    setOnionSkin(s);
}

void SketchCanvas::setOnionSkinFrames(int before, int after)
{
    OnionSkinSettings s = mOnion;
    s.before = before;
    s.after = after;
    setOnionSkin(s);
}

void SketchCanvas::setOnionSkinOpacity(double opacity)
{
    OnionSkinSettings s = mOnion;
    s.opacity = opacity;
    setOnionSkin(s);
}

bool SketchCanvas::antialiasesNextFrame() const
{
    const AaMode mode = mRenderer->antialiasing();
    return mode == AaMode::Msaa ||
           (mode == AaMode::Fxaa && (!mMotionClock.isValid() || mMotionClock.elapsed() >= kStillMs));
}

bool SketchCanvas::isExposed() const
{
    return mWindow->isExposed();
}

void SketchCanvas::requestFrame()
{
    mWindow->update();
}

void SketchCanvas::markMotion()
{
    mMotionClock.start();
}

void SketchCanvas::markOverlayDirty()
{
    mOverlayDirty = true;
    requestFrame();
}

void SketchCanvas::onCharacterChanged()
{
    const Character *character = mDocument->character();
    mRenderer->setCharacter(character, static_cast<float>(sceneUnit(character)));
    // The same character again (another file of it, other units): the view moves with the world
    // and keeps showing the poses on their strokes. Another one is framed now when the canvas
    // has its size, else on its first frame (the viewport decides).
    if (const std::optional<WorldMapping> &mapping = mDocument->characterMapping())
        mCamera.mapWorld(*mapping);
    else
        mCamera.requestFraming(isVisible() && width() > 0 && height() > 0);
    mStroke.clearAnimation();
    mRestJoints.clear();
    if (character)
        for (const RigidTransform &t : restWorldTransforms(character->skeleton))
            mRestJoints.push_back(t.translation);
    onProjectChanged();
    onPoseChanged();
}

void SketchCanvas::onPoseChanged()
{
    markMotion(); // scrubbing, playing or posing: the still frame that follows gets antialiased
    mPoseDirty = true;
    markOverlayDirty();
    const Character *character = mDocument->character();
    if (!character) {
        mSkinning.clear();
        mRenderer->setShadow({});
        return;
    }
    // Everything the frame needs from the pose is computed here, on the CPU, with core's FK.
    mSkinning = skinningTransforms(character->skeleton, mDocument->pose());
    const Eigen::AlignedBox3d box = characterBounds(*character, mDocument->pose());
    const double margin = 0.45 * sceneUnit(character);
    const Vec4 area(box.center().x(), box.center().z(), box.sizes().x() / 2 + margin,
                    box.sizes().z() / 2 + margin);
    mRenderer->setShadow(
        contactShadowImage(contactShadowBones(*character, mDocument->pose(), shaders::kMaxShadowBones), area,
                           sceneUnit(character), shaders::kShadowImageSize));
}

void SketchCanvas::onProjectChanged()
{
    const Character *character = mDocument->character();
    mRenderer->setGhosts(
        character ? onionGhosts(mDocument->project(), character->skeleton, mDocument->currentFrame(), mOnion)
                  : std::vector<OnionGhost>{});
    const ReferenceImage *image = referenceImageFor(mDocument->project(), mDocument->currentFrame());
    mRenderer->setReferenceImage(image ? resolveReferencePath(image->path, mDocument->filePath()) : QString(),
                                 image ? static_cast<float>(image->opacity) : 0.0f);
    markOverlayDirty();
}

std::vector<Vec3> SketchCanvas::shownJoints(const std::vector<RigidTransform> &skinning) const
{
    std::vector<Vec3> joints(mRestJoints.size());
    for (size_t j = 0; j < joints.size() && j < skinning.size(); ++j)
        joints[j] = skinning[j].apply(mRestJoints[j]);
    return joints;
}

void SketchCanvas::rebuildOverlay(std::span<const Vec3> joints, std::span<const RigidTransform> skinning)
{
    CanvasOverlayInput in;
    in.character = mDocument->character();
    in.joints = joints;
    in.skinning = skinning;
    in.camera = camera();
    in.viewport = viewport();
    in.keyframe = keyframeAt(mDocument->project(), mDocument->currentFrame());
    in.showLineOfAction = mShowLineOfAction && !mStroke.isDrawing();
    in.showHistory = mShowHistory;
    in.shot = mDocument->project().shotCamera ? &*mDocument->project().shotCamera : nullptr;
    if (mTool)
        in.hoveredLine = mTool->hoveredBodyLine().toStdString();
    std::vector<Vec3> pins, contacts;
    if (in.keyframe && !mStroke.isDrawing()) {
        for (const JointPin &pin : in.keyframe->pins)
            pins.push_back(pin.position);
        for (const JointPin &contact : in.keyframe->contacts)
            contacts.push_back(contact.position);
    }
    in.pins = pins;
    in.contacts = contacts;
    in.hoveredJoint = mDrag == Drag::None ? mHoveredJoint : -1;
    in.stroke = mStroke.points();
    in.strokeWidths = mStroke.widths();
    mRenderer->setOverlay(buildCanvasOverlay(in));
    mOverlayDirty = false;
}

void SketchCanvas::initializeGl()
{
    connect(mWindow->context(), &QOpenGLContext::aboutToBeDestroyed, this, &SketchCanvas::releaseGl);
    if (!mRenderer->initialize())
        qWarning("linea: the canvas could not build its shaders; it will stay empty");
    const Character *character = mDocument->character();
    mRenderer->setCharacter(character, static_cast<float>(sceneUnit(character)));
    mPoseDirty = mOverlayDirty = true;
}

void SketchCanvas::releaseGl()
{
    if (!mRenderer->isReady() || !mWindow->context())
        return;
    mWindow->makeCurrent();
    mRenderer->release();
    mWindow->doneCurrent();
}

const std::vector<RigidTransform> &SketchCanvas::shownSkinning() const
{
    const std::vector<RigidTransform> *preview = mStroke.shownSkinning();
    return preview ? *preview : mSkinning;
}

void SketchCanvas::drawFrame(unsigned target)
{
    mCamera.advance();
    const std::vector<RigidTransform> &shown = shownSkinning();
    if (mPoseDirty)
        mRenderer->setSkinning(shown);
    const std::vector<Vec3> joints = shownJoints(shown);
    if (mOverlayDirty)
        rebuildOverlay(joints, shown);
    CanvasView view;
    view.camera = camera();
    view.viewport = viewport();
    view.pixelRatio = devicePixelRatioF();
    view.unit = sceneUnit(mDocument->character());
    view.still = antialiasesNextFrame();
    view.joints = joints;
    view.referenceFrame = referenceFrame(mDocument->project(), view.camera, view.viewport);
    if (const Character *character = mDocument->character())
        view.parents = character->skeleton.parents;
    if (!mRenderer->draw(target, view))
        mStillFrame.start();
    mStroke.setFrameCost(mRenderer->lastFrameTimes().total);
    mPoseDirty = false;
}

void SketchCanvas::paintGl()
{
    if (!mRenderer->isReady())
        return;
    drawFrame(mWindow->defaultFramebufferObject());
    ++mPaintedFrames;
}

void SketchCanvas::paintNow()
{
    mWindow->paintNow();
}

QImage SketchCanvas::grabFramebuffer()
{
    if (!mWindow->isValid())
        mWindow->paintNow(); // the first paint creates the context
    if (!mWindow->isValid())
        return {};
    mWindow->makeCurrent();
    const Viewport vp = viewport();
    const QSize size(static_cast<int>(std::lround(vp.width * devicePixelRatioF())),
                     static_cast<int>(std::lround(vp.height * devicePixelRatioF())));
    QOpenGLFramebufferObject target(size, QOpenGLFramebufferObject::Depth);
    drawFrame(target.handle());
    QImage image(size, QImage::Format_RGBA8888);
    QOpenGLFunctions *gl = mWindow->context()->functions();
    gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl->glReadPixels(0, 0, size.width(), size.height(), GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
    target.release();
    mWindow->doneCurrent();
    // The window shows colour only (no alpha); GL's rows go bottom up.
    return image.convertToFormat(QImage::Format_RGBX8888).mirrored().convertToFormat(QImage::Format_RGB32);
}

void SketchCanvas::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    mCamera.setViewport(viewport());
    markOverlayDirty();
    if (!mCamera.isGliding())
        emit cameraChanged();
}

void SketchCanvas::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    mCamera.setViewport(viewport());
}

void SketchCanvas::takeFocus()
{
    // The GL surface is a window that takes no focus (so keys reach the widgets): a click in it
    // activates the main window as a click on any widget would, and its shortcuts then work.
    if (!isActiveWindow())
        activateWindow();
    setFocus(Qt::MouseFocusReason);
}

void SketchCanvas::mousePressEvent(QMouseEvent *event)
{
    takeFocus();
    const bool alt = event->modifiers() & Qt::AltModifier;
    if (event->button() == Qt::RightButton || (event->button() == Qt::LeftButton && alt))
        mDrag = Drag::Orbit;
    else if (event->button() == Qt::MiddleButton)
        mDrag = Drag::Pan;
    else if (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier))
        togglePinAt(event->position());
    else if (event->button() == Qt::LeftButton && !mTabletDown) {
        mDrag = Drag::Stroke;
        mStroke.begin(toVec2(event->position()), -1, camera(), viewport());
    }
    if (mDrag == Drag::Orbit || mDrag == Drag::Pan)
        mCamera.stop();
    mLastMouse = event->position();
}

void SketchCanvas::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF delta = event->position() - mLastMouse;
    mLastMouse = event->position();
    switch (mDrag) {
    case Drag::Orbit:
        mCamera.turn(delta.x(), delta.y());
        break;
    case Drag::Pan:
        mCamera.pan(toVec2(delta));
        break;
    case Drag::Stroke:
        if (!mTabletDown)
            mStroke.extend(toVec2(event->position()), -1);
        break;
    case Drag::None:
        hoverJoint(event->position());
        break;
    }
}

void SketchCanvas::mouseReleaseEvent(QMouseEvent *event)
{
    if (mDrag == Drag::Stroke && event->button() == Qt::LeftButton && !mTabletDown) {
        mDrag = Drag::None;
        mStroke.finish(event->modifiers() & Qt::ShiftModifier);
        return;
    }
    if (mDrag != Drag::Stroke)
        mDrag = Drag::None;
}

void SketchCanvas::tabletEvent(QTabletEvent *event)
{
    const bool alt = event->modifiers() & Qt::AltModifier;
    switch (event->type()) {
    case QEvent::TabletPress:
        if (event->button() != Qt::LeftButton || alt || mDrag != Drag::None) {
            event->ignore(); // other pen buttons come back as mouse events: orbit, pan
            return;
        }
        takeFocus();
        mTabletDown = true;
        mDrag = Drag::Stroke;
        mStroke.begin(toVec2(event->position()), event->pressure(), camera(), viewport());
        break;
    case QEvent::TabletMove:
        if (!mTabletDown) {
            event->ignore();
            return;
        }
        mStroke.extend(toVec2(event->position()), event->pressure());
        break;
    case QEvent::TabletRelease:
        if (!mTabletDown) {
            event->ignore();
            return;
        }
        mTabletDown = false;
        mDrag = Drag::None;
        mStroke.finish(event->modifiers() & Qt::ShiftModifier);
        break;
    default:
        event->ignore();
        return;
    }
    event->accept();
}

void SketchCanvas::wheelEvent(QWheelEvent *event)
{
    mCamera.zoom(toVec2(event->position()), event->angleDelta().y() / kWheelStep);
    event->accept();
}

} // namespace linea
