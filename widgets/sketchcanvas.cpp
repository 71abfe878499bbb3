#include "sketchcanvas.h"

#include "canvas/canvasoverlay.h"
#include "canvas/floorgrid.h"
#include "canvas/referenceimage.h"
#include "canvas/screentiles.h"
#include "document.h"
#include "gl/shaders.h"
#include "scenegeometry.h"
#include "sketchtool.h"
#include "skeleton/skinning.h"

#include "anim/keyframeops.h"

#include <QImageReader>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace linea {

namespace {
constexpr double kWheelStep = 120.0; // one notch of angleDelta()
constexpr int kStillMs = 150;        // FXAA frames follow this long after the last motion
Vec2 toVec2(const QPointF &p)
{
    return {p.x(), p.y()};
}
double msSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

SketchCanvas::SketchCanvas(Document *document, QWidget *parent) : QOpenGLWidget(parent), mDocument(document)
{
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    setAttribute(Qt::WA_TabletTracking, false);
    mOrbit.setPreset(ViewPreset::ThreeQuarter);
    mTransitionTicks.setInterval(15);
    connect(&mTransitionTicks, &QTimer::timeout, this, qOverload<>(&QWidget::update));
    mStillFrame.setSingleShot(true);
    mStillFrame.setInterval(kStillMs);
    connect(&mStillFrame, &QTimer::timeout, this, qOverload<>(&QWidget::update));
    mAnimationTicks.setInterval(15);
    connect(&mAnimationTicks, &QTimer::timeout, this, &SketchCanvas::tickAnimation);
    SolveOptions preview; // a preview must fit in a frame: fewer iterations, the same solver
    preview.solver.maxIterations = 12;
    mPreviewSolver = StrokeSolver(preview);
    mOnion = OnionSkinSettings::fromSettings();
    connect(mDocument, &Document::characterChanged, this, &SketchCanvas::onCharacterChanged);
    connect(mDocument, &Document::poseChanged, this, &SketchCanvas::onPoseChanged);
    connect(mDocument, &Document::projectChanged, this, &SketchCanvas::onProjectChanged);
    connect(mDocument, &Document::currentFrameChanged, this, &SketchCanvas::onProjectChanged);
    connect(this, &SketchCanvas::cameraChanged, this, &SketchCanvas::markOverlayDirty);
    onCharacterChanged();
}

SketchCanvas::~SketchCanvas()
{
    // QOpenGLWidget's destructor destroys the context, whose aboutToBeDestroyed would then call
    // releaseGl on an object that is no longer a SketchCanvas (UBSan: dynamic-type-mismatch).
    if (QOpenGLContext *gl = context())
        disconnect(gl, nullptr, this, nullptr);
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

void SketchCanvas::setSketchTool(SketchTool *tool)
{
    if (mTool)
        disconnect(mTool, nullptr, this, nullptr);
    mTool = tool;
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

void SketchCanvas::setOnionSkinEnabled(bool on)
{
    mOnion.enabled = on;
    onProjectChanged();
}

void SketchCanvas::setOnionSkinFrames(int before, int after)
{
    mOnion.before = std::clamp(before, 0, 10);
    mOnion.after = std::clamp(after, 0, 10);
    onProjectChanged();
}

void SketchCanvas::setOnionSkinOpacity(double opacity)
{
    mOnion.opacity = std::clamp(opacity, 0.0, 1.0);
    onProjectChanged();
}

void SketchCanvas::reloadOnionSkinSettings()
{
    mOnion = OnionSkinSettings::fromSettings();
    onProjectChanged();
}

void SketchCanvas::markOverlayDirty()
{
    mOverlayDirty = true;
    update();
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

bool SketchCanvas::antialiasesNextFrame() const
{
    return mAaMode == AaMode::Msaa ||
           (mAaMode == AaMode::Fxaa && (!mMotionClock.isValid() || mMotionClock.elapsed() >= kStillMs));
}

void SketchCanvas::moveCamera(const OrbitCamera &orbit)
{
    markMotion();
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

OrbitCamera SketchCanvas::framedCamera(const OrbitCamera &from, bool wholeSequence) const
{
    OrbitCamera to = from;
    const Character *character = mDocument->character();
    if (!character)
        return to;
    Eigen::AlignedBox3d box = characterBounds(*character, mDocument->pose());
    // An opened project plays in the view it opens with: a jump's apex must not leave it. Every
    // frame, not only the keys: smooth interpolation can overshoot a key (at most 240 samples).
    if (wholeSequence && !mDocument->project().keyframes.empty()) {
        const int length = std::max(mDocument->project().length, 1);
        const int step = std::max(1, length / 240);
        for (int frame = 0; frame < length; frame += step)
            box.extend(characterBounds(*character, mDocument->poseAt(frame)));
        // A little room: the framing fits the box's outline, and a moving figure near the top
        // edge reads as cut off even when its mesh is just inside.
        const Vec3 pad = 0.06 * box.sizes();
        box.extend(box.min() - pad);
        box.extend(box.max() + pad);
    }
    to.frame(box, viewport());
    return to;
}

void SketchCanvas::onCharacterChanged()
{
    mMeshDirty = true;
    // Framed now when the canvas has its size, else on its first paint (the viewport decides).
    mNeedsFraming = true;
    if (isVisible() && width() > 0 && height() > 0)
        frameIfNeeded();
    mAnimation.clear();
    mRestJoints.clear();
    if (const Character *character = mDocument->character())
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
        mBackdrop.setShadow({});
        return;
    }
    // Everything the frame needs from the pose is computed here, on the CPU, with core's FK.
    mSkinning = skinningTransforms(character->skeleton, mDocument->pose());
    const Eigen::AlignedBox3d box = characterBounds(*character, mDocument->pose());
    const double margin = 0.45 * sceneUnit(character);
    const Vec4 area(box.center().x(), box.center().z(), box.sizes().x() / 2 + margin,
                    box.sizes().z() / 2 + margin);
    mBackdrop.setShadow(
        contactShadowImage(contactShadowBones(*character, mDocument->pose(), shaders::kMaxShadowBones), area,
                           sceneUnit(character), shaders::kShadowImageSize));
}

void SketchCanvas::onProjectChanged()
{
    const Character *character = mDocument->character();
    mGhosts = character ? onionGhosts(mDocument->project(), character->skeleton, mDocument->currentFrame(), mOnion)
                        : std::vector<OnionGhost>{};
    const ReferenceImage *image = referenceImageFor(mDocument->project(), mDocument->currentFrame());
    const QString path = image ? resolveReferencePath(image->path, mDocument->filePath()) : QString();
    mImageOpacity = image ? static_cast<float>(image->opacity) : 0.0f;
    if (path != mImagePath) {
        mImagePath = path;
        mImageDirty = true;
    }
    markOverlayDirty();
}

void SketchCanvas::updateReferenceImage()
{
    QImage image;
    if (!mImagePath.isEmpty()) {
        QImageReader reader(mImagePath);
        reader.setAutoTransform(true);
        image = reader.read();
        if (image.isNull())
            qWarning("linea: the reference image %s could not be read", qPrintable(mImagePath));
    }
    mImageSize = image.size();
    mImage.setImage(image);
    mImageDirty = false;
}

void SketchCanvas::initializeGL()
{
    initializeOpenGLFunctions();
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &SketchCanvas::releaseGl);
    const bool ok = mBackdrop.initialize(this) && mMesh.initialize(this) && mOverlay.initialize(this) &&
                    mImage.initialize(this) && mFxaa.initialize(this);
    if (!ok)
        qWarning("linea: the canvas could not build its shaders; it will stay empty");
    mMsaa.initialize(this);
    mGridValid = false;
    mAaMode = chooseAaMode(reinterpret_cast<const char *>(glGetString(GL_RENDERER)));
    mGlReady = true;
    mMeshDirty = mPoseDirty = mOverlayDirty = mImageDirty = true;
}

void SketchCanvas::releaseGl()
{
    if (!mGlReady)
        return;
    makeCurrent();
    mBackdrop.release();
    mMesh.release();
    mOverlay.release();
    mImage.release();
    mFxaa.release();
    mMsaa.release();
    mGlReady = false;
    doneCurrent();
}

void SketchCanvas::resizeGL(int, int)
{
    if (!mTransition.isActive())
        emit cameraChanged();
}

std::vector<Vec3> SketchCanvas::shownJoints() const
{
    std::vector<Vec3> joints(mRestJoints.size());
    for (size_t j = 0; j < joints.size() && j < mShownSkinning.size(); ++j)
        joints[j] = mShownSkinning[j].apply(mRestJoints[j]);
    return joints;
}

std::vector<OverlayVertex> SketchCanvas::overlayVertices() const
{
    const std::vector<Vec3> joints = shownJoints();
    CanvasOverlayInput in;
    in.character = mDocument->character();
    in.joints = joints;
    in.camera = camera();
    in.viewport = viewport();
    in.keyframe = keyframeAt(mDocument->project(), mDocument->currentFrame());
    in.showLineOfAction = mShowLineOfAction && mDrag != Drag::Stroke;
    in.showHistory = mShowHistory;
    if (mTool)
        in.hoveredLine = mTool->hoveredBodyLine().toStdString();
    in.stroke = mStroke;
    in.strokeWidths = mStrokeWidths;
    return buildCanvasOverlay(in);
}

void SketchCanvas::uploadScene()
{
    const Character *character = mDocument->character();
    if (mMeshDirty && character)
        mMesh.setCharacter(*character, static_cast<float>(sceneUnit(character)));
    const double elapsed = static_cast<double>(mAnimationClock.isValid() ? mAnimationClock.elapsed() : 1e9);
    const std::vector<RigidTransform> &shown = mPreviewSkinning        ? *mPreviewSkinning
                                               : mAnimation.playing(elapsed) ? mAnimation.skinningAt(elapsed)
                                                                             : mSkinning;
    if (mPoseDirty || !mGhosts.empty() || shown.size() != mShownSkinning.size()) {
        mShownSkinning = shown;
        mMesh.setSkinning(mShownSkinning);
    }
    if (mImageDirty)
        updateReferenceImage();
    if (mOverlayDirty)
        mOverlay.setVertices(overlayVertices());
    mMeshDirty = mPoseDirty = mOverlayDirty = false;
}

void SketchCanvas::frameIfNeeded()
{
    if (!mNeedsFraming || !mDocument->character())
        return;
    mNeedsFraming = false;
    mTransition.stop();
    mOrbit = framedCamera(mOrbit, true);
    emit cameraChanged();
}

void SketchCanvas::advanceTransition()
{
    frameIfNeeded();
    if (!mTransition.isActive()) {
        mTransitionTicks.stop();
        return;
    }
    markMotion();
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
    frame.fbWidth = static_cast<int>(std::lround(width() * devicePixelRatioF()));
    frame.fbHeight = static_cast<int>(std::lround(height() * devicePixelRatioF()));
    return frame;
}

std::vector<QRect> SketchCanvas::characterTilesFb(const RenderFrame &frame) const
{
    // Each bone's screen box, padded by the body's thickness at its distance (a tight bound is
    // not needed: FXAA leaves flat pixels as they are, the boxes only limit its cost), then the
    // 16-pixel tiles they touch: spread limbs leave most of their bounding box out.
    const Viewport vp = viewport();
    const Camera cam = camera();
    const Vec3 forward = viewFrame(cam).forward;
    const double focal = vp.height / (2.0 * std::tan(cam.fovDeg * M_PI / 360.0));
    const double s = devicePixelRatioF();
    const std::vector<Vec3> joints = shownJoints();
    const std::vector<int> &parents = mDocument->character()->skeleton.parents;
    std::vector<Vec2> screen(joints.size());
    std::vector<double> pads(joints.size());
    for (size_t j = 0; j < joints.size(); ++j) {
        const double depth = std::max((joints[j] - cam.eye).dot(forward), 1e-6);
        pads[j] = 0.16 * frame.unit * focal / depth + 3.0;
        screen[j] = projectToPixels(cam, vp, joints[j]);
    }
    std::vector<QRect> boxes;
    for (size_t j = 0; j < joints.size(); ++j) {
        const size_t p = j < parents.size() && parents[j] >= 0 ? size_t(parents[j]) : j;
        const double pad = std::max(pads[j], pads[p]);
        const Vec2 lo = screen[j].cwiseMin(screen[p]).array() - pad, hi = screen[j].cwiseMax(screen[p]).array() + pad;
        boxes.push_back(QRect(QPoint(static_cast<int>(lo.x() * s), static_cast<int>(frame.fbHeight - hi.y() * s)),
                              QPoint(static_cast<int>(hi.x() * s) + 1, static_cast<int>(frame.fbHeight - lo.y() * s) + 1)));
    }
    return tileRuns(boxes, QRect(0, 0, frame.fbWidth, frame.fbHeight), 16);
}

void SketchCanvas::drawCharacterPasses(const RenderFrame &frame, bool multisampled)
{
    auto clock = std::chrono::steady_clock::now();
    const auto lap = [&](double &slot) {
        if (mFrameTiming != FrameTiming::Passes)
            return;
        glFinish();
        slot = msSince(clock);
        clock = std::chrono::steady_clock::now();
    };
    glViewport(0, 0, frame.fbWidth, frame.fbHeight);
    glClearDepthf(1.0f);
    // Only depth: the backdrop covers every pixel, drawn first; the character is depth tested.
    glClear(GL_DEPTH_BUFFER_BIT);
    updateGrid();
    mBackdrop.draw(frame, multisampled);
    if (mImage.hasImage())
        mImage.draw(frame, fitImageRect(mImageSize, QSizeF(frame.width, frame.height)), mImageOpacity);
    lap(mTimes.backdrop);
    if (!mGhosts.empty())
        mMesh.setSkinning(mShownSkinning);
    mMesh.draw(frame);
    for (const OnionGhost &ghost : mGhosts) {
        mMesh.setSkinning(ghost.skinning);
        MeshLook look;
        look.tint = ghost.before ? Vec3f(0.25f, 0.45f, 0.95f) : Vec3f(0.95f, 0.40f, 0.25f);
        look.tintAmount = 0.6f;
        look.opacity = ghost.opacity;
        mMesh.draw(frame, look);
    }
    // The mesh now holds a ghost's skinning: the next frame re-uploads the shown pose, even when
    // the ghosts are gone by then.
    if (!mGhosts.empty())
        mPoseDirty = true;
    lap(mTimes.scene);
}

void SketchCanvas::updateGrid()
{
    const Camera cam = camera();
    const Viewport vp = viewport();
    const double unit = sceneUnit(mDocument->character());
    if (mGridValid && cam.eye == mGridCamera.eye && cam.target == mGridCamera.target && cam.up == mGridCamera.up &&
        cam.fovDeg == mGridCamera.fovDeg && vp.width == mGridViewport.width && vp.height == mGridViewport.height &&
        unit == mGridUnit)
        return;
    FloorGridStyle style;
    style.unit = unit;
    style.centre = Vec2(cam.target.x(), cam.target.z());
    mBackdrop.setGrid(floorGridVertices(cam, vp, style));
    mGridCamera = cam;
    mGridViewport = vp;
    mGridUnit = unit;
    mGridValid = true;
}

void SketchCanvas::drawScene(GLuint target)
{
    const RenderFrame frame = renderFrame();
    const auto start = std::chrono::steady_clock::now();
    const bool msaa = mAaMode == AaMode::Msaa && mMsaa.ensure(frame.fbWidth, frame.fbHeight);
    if (msaa)
        mMsaa.bind();
    drawCharacterPasses(frame, msaa);
    auto clock = std::chrono::steady_clock::now();
    // FXAA costs as much as the rest of a software frame: moving frames go without it, and
    // the still frame that follows is smoothed.
    if (mAaMode == AaMode::Fxaa && !mRestJoints.empty()) {
        if (antialiasesNextFrame())
            mFxaa.apply(characterTilesFb(frame), frame.fbWidth, frame.fbHeight);
        else
            mStillFrame.start();
    }
    if (mFrameTiming == FrameTiming::Passes) {
        glFinish();
        mTimes.antialias = msSince(clock);
        clock = std::chrono::steady_clock::now();
    }
    mOverlay.draw(frame);
    if (msaa)
        mMsaa.resolveInto(target);
    if (mFrameTiming != FrameTiming::Off) {
        glFinish();
        mTimes.overlay = msSince(clock);
        mTimes.total = msSince(start);
    }
}

void SketchCanvas::paintGL()
{
    if (!mGlReady)
        return;
    advanceTransition();
    uploadScene();
    drawScene(defaultFramebufferObject());
    ++mPaintedFrames;
}

void SketchCanvas::mousePressEvent(QMouseEvent *event)
{
    const bool alt = event->modifiers() & Qt::AltModifier;
    if (event->button() == Qt::RightButton || (event->button() == Qt::LeftButton && alt))
        mDrag = Drag::Orbit;
    else if (event->button() == Qt::MiddleButton)
        mDrag = Drag::Pan;
    else if (event->button() == Qt::LeftButton && !mTabletDown)
        beginStroke(event->position(), -1);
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
        if (!mTabletDown)
            extendStroke(event->position(), -1);
        break;
    case Drag::None:
        break;
    }
}

void SketchCanvas::mouseReleaseEvent(QMouseEvent *event)
{
    if (mDrag == Drag::Stroke && event->button() == Qt::LeftButton && !mTabletDown) {
        finishStroke(event->modifiers() & Qt::ShiftModifier);
        return;
    }
    if (mDrag != Drag::Stroke)
        mDrag = Drag::None;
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
