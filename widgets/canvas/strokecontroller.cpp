#include "canvas/strokecontroller.h"

#include "canvas/sketchtool.h"
#include "document.h"

#include "anim/keyframeops.h"
#include "skeleton/skinning.h"
#include "solve/strokehistory.h"

#include <QGuiApplication>

#include <chrono>

namespace linea {

namespace {
constexpr double kMouseWidthPx = 3.0;
constexpr double kMinPenWidthPx = 1.0, kMaxPenWidthPx = 7.0;
constexpr double kFrameBudgetMs = 1000.0 / 30.0; ///< the preview must keep the canvas at 30 fps
constexpr int kMinPreviewPoints = 8;
constexpr qint64 kSlowRetryMs = 600; ///< after a slow preview, wait this long before another

double strokeWidth(double pressure)
{
    return pressure < 0 ? kMouseWidthPx : kMinPenWidthPx + (kMaxPenWidthPx - kMinPenWidthPx) * pressure;
}
} // namespace

StrokeController::StrokeController(Document *document, QObject *parent) : QObject(parent), mDocument(document)
{
    SolveOptions preview; // a preview must fit in a frame: fewer iterations, the same solver
    preview.solver.maxIterations = 12;
    mPreviewSolver = StrokeSolver(preview);
    mAnimationTicks.setInterval(15);
    connect(&mAnimationTicks, &QTimer::timeout, this, &StrokeController::tickAnimation);
}

void StrokeController::setSketchTool(SketchTool *tool)
{
    mTool = tool;
}

const std::vector<RigidTransform> *StrokeController::shownSkinning() const
{
    if (mPreview)
        return &*mPreview;
    const double elapsed = static_cast<double>(mAnimationClock.isValid() ? mAnimationClock.elapsed() : 1e9);
    return mAnimation.playing(elapsed) ? &mAnimation.skinningAt(elapsed) : nullptr;
}

void StrokeController::begin(const Vec2 &at, double pressure, const Camera &camera, const Viewport &viewport)
{
    mDrawing = true;
    mPoints = {at};
    mWidths = {strokeWidth(pressure)};
    mCamera = camera;
    mViewport = viewport;
    mStart = mDocument->pose();
    mPreview.reset();
    mPreviewCount = 0;
    mLastPreviewAt = -1;
    mPreviewClock.start();
    mAnimationTicks.stop();
    mAnimationClock.invalidate();
    emit shownPoseChanged();
    emit strokeChanged();
}

void StrokeController::extend(const Vec2 &at, double pressure)
{
    if (!mDrawing)
        return;
    mPoints.push_back(at);
    mWidths.push_back(strokeWidth(pressure));
    emit strokeChanged();
    runPreview();
}

Stroke StrokeController::strokeToSolve(bool secondaryModifier) const
{
    Stroke stroke;
    const bool secondary = secondaryModifier || (mTool && mTool->secondary());
    stroke.kind = secondary ? StrokeKind::Secondary : StrokeKind::LineOfAction;
    stroke.bodyLine = mTool ? mTool->bodyLine().toStdString() : std::string("auto");
    stroke.camera = mCamera;
    stroke.viewport = mViewport;
    stroke.points = mPoints;
    if (const Keyframe *key = keyframeAt(mDocument->project(), mDocument->currentFrame()))
        stroke.pins = key->pins; // the preview holds them as the solve will
    return stroke;
}

std::string StrokeController::primaryLineFor(const Stroke &stroke) const
{
    const Keyframe *key = keyframeAt(mDocument->project(), mDocument->currentFrame());
    if (stroke.kind != StrokeKind::Secondary || !key)
        return {};
    for (auto it = key->strokes.rbegin(); it != key->strokes.rend(); ++it)
        if (it->kind == StrokeKind::LineOfAction && it->result && !isLimbLineId(it->result->bodyLine))
            return it->result->bodyLine;
    return {};
}

void StrokeController::runPreview()
{
    const Character *character = mDocument->character();
    if (!character || mPoints.size() < kMinPreviewPoints)
        return;
    const qint64 now = mPreviewClock.elapsed();
    // One preview a frame at most, and none for a while after one that would drop below 30 fps.
    const double frameMs = mFrameCostMs > 0 ? mFrameCostMs : 10.0;
    const bool slow = mLastPreviewMs + frameMs > kFrameBudgetMs;
    if (mLastPreviewAt >= 0 &&
        (now - mLastPreviewAt < kFrameBudgetMs || (slow && now - mLastPreviewAt < kSlowRetryMs)))
        return;
    const auto start = std::chrono::steady_clock::now();
    const Stroke stroke = strokeToSolve(QGuiApplication::keyboardModifiers() & Qt::ShiftModifier);
    Pose solved;
    followProject(mPreviewSolver, mDocument->project());
    if (mPreviewSolver.solve(*character, stroke, mStart, primaryLineFor(stroke), solved)) {
        mPreview = skinningTransforms(character->skeleton, solved);
        ++mPreviewCount;
        emit shownPoseChanged();
    }
    mLastPreviewMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    mLastPreviewAt = mPreviewClock.elapsed();
}

void StrokeController::clearStroke()
{
    mDrawing = false;
    mPoints.clear();
    mWidths.clear();
    mPreview.reset();
    emit shownPoseChanged();
    emit strokeChanged();
}

void StrokeController::finish(bool secondaryModifier)
{
    if (!mDrawing)
        return;
    const Character *character = mDocument->character();
    if (mPoints.size() < 2 || !character) {
        clearStroke();
        return;
    }
    Stroke stroke = strokeToSolve(secondaryModifier);
    const std::string primary = primaryLineFor(stroke);
    clearStroke();
    if (const QString message = mDocument->addStroke(stroke); !message.isEmpty()) {
        emit refused(message);
        return;
    }
    // The document holds the final pose; replay the chosen line alone (one candidate, cheap)
    // from where the stroke started to record the iterations the user sees converging.
    const Keyframe *key = keyframeAt(mDocument->project(), mDocument->currentFrame());
    if (!key || key->strokes.empty() || !key->strokes.back().result)
        return;
    stroke.bodyLine = key->strokes.back().result->bodyLine;
    mAnimation.begin(character->skeleton, mStart);
    Pose ignored;
    followProject(mAnimationSolver, mDocument->project());
    mAnimationSolver.solve(*character, stroke, mStart, primary, ignored, mAnimation.recorder());
    mAnimation.finish(mDocument->pose());
    mAnimationClock.start();
    mAnimationTicks.start();
    emit shownPoseChanged();
}

void StrokeController::clearAnimation()
{
    mAnimation.clear();
    mAnimationTicks.stop();
}

void StrokeController::tickAnimation()
{
    const double elapsed = static_cast<double>(mAnimationClock.isValid() ? mAnimationClock.elapsed() : 1e9);
    if (!mAnimation.playing(elapsed))
        mAnimationTicks.stop();
    emit shownPoseChanged();
}

} // namespace linea
