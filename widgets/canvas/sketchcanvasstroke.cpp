// SketchCanvas, drawing: mouse and tablet strokes, the live preview solve while drawing and the
// pose converging after release (split from sketchcanvas.cpp to keep each file readable).
#include "sketchcanvas.h"

#include "document.h"
#include "sketchtool.h"
#include "skeleton/skinning.h"

#include "anim/keyframeops.h"

#include <QGuiApplication>
#include <QTabletEvent>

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

void SketchCanvas::beginStroke(const QPointF &at, double pressure)
{
    mDrag = Drag::Stroke;
    mStroke = {Vec2(at.x(), at.y())};
    mStrokeWidths = {strokeWidth(pressure)};
    mStrokeStart = mDocument->pose();
    mPreviewSkinning.reset();
    mPreviewCount = 0;
    mLastPreviewAt = -1;
    mPreviewClock.start();
    mAnimationTicks.stop();
    mAnimationClock.invalidate();
    mPoseDirty = true;
    markOverlayDirty();
}

void SketchCanvas::extendStroke(const QPointF &at, double pressure)
{
    markMotion();
    mStroke.emplace_back(at.x(), at.y());
    mStrokeWidths.push_back(strokeWidth(pressure));
    markOverlayDirty();
    runPreview();
}

Stroke SketchCanvas::strokeToSolve(bool secondaryModifier) const
{
    Stroke stroke;
    const bool secondary = secondaryModifier || (mTool && mTool->secondary());
    stroke.kind = secondary ? StrokeKind::Secondary : StrokeKind::LineOfAction;
    stroke.bodyLine = mTool ? mTool->bodyLine().toStdString() : std::string("auto");
    stroke.camera = camera();
    stroke.viewport = viewport();
    stroke.points = mStroke;
    return stroke;
}

std::string SketchCanvas::primaryLineFor(const Stroke &stroke) const
{
    const Keyframe *key = keyframeAt(mDocument->project(), mDocument->currentFrame());
    if (stroke.kind != StrokeKind::Secondary || !key)
        return {};
    for (auto it = key->strokes.rbegin(); it != key->strokes.rend(); ++it)
        if (it->kind == StrokeKind::LineOfAction && it->result)
            return it->result->bodyLine;
    return {};
}

void SketchCanvas::runPreview()
{
    const Character *character = mDocument->character();
    if (!character || mStroke.size() < kMinPreviewPoints)
        return;
    const qint64 now = mPreviewClock.elapsed();
    // One preview a frame at most, and none for a while after one that would drop below 30 fps.
    const double frameMs = mTimes.total > 0 ? mTimes.total : 10.0;
    const bool slow = mLastPreviewMs + frameMs > kFrameBudgetMs;
    if (mLastPreviewAt >= 0 && (now - mLastPreviewAt < kFrameBudgetMs || (slow && now - mLastPreviewAt < kSlowRetryMs)))
        return;
    const auto start = std::chrono::steady_clock::now();
    const Stroke stroke = strokeToSolve(QGuiApplication::keyboardModifiers() & Qt::ShiftModifier);
    Pose solved;
    if (mPreviewSolver.solve(*character, stroke, mStrokeStart, primaryLineFor(stroke), solved)) {
        mPreviewSkinning = skinningTransforms(character->skeleton, solved);
        mPoseDirty = true;
        ++mPreviewCount;
    }
    mLastPreviewMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    mLastPreviewAt = mPreviewClock.elapsed();
    update();
}

void SketchCanvas::finishStroke(bool secondaryModifier)
{
    mDrag = Drag::None;
    mPreviewSkinning.reset();
    mPoseDirty = true;
    const Character *character = mDocument->character();
    if (mStroke.size() < 2 || !character) {
        mStroke.clear();
        mStrokeWidths.clear();
        markOverlayDirty();
        return;
    }
    Stroke stroke = strokeToSolve(secondaryModifier);
    const std::string primary = primaryLineFor(stroke);
    mStroke.clear();
    mStrokeWidths.clear();
    markOverlayDirty();
    if (const QString refused = mDocument->addStroke(stroke); !refused.isEmpty()) {
        emit strokeRefused(refused);
        return;
    }
    // The document holds the final pose; replay the chosen line alone (one candidate, cheap)
    // from where the stroke started to record the iterations the user sees converging.
    const Keyframe *key = keyframeAt(mDocument->project(), mDocument->currentFrame());
    if (!key || key->strokes.empty() || !key->strokes.back().result)
        return;
    stroke.bodyLine = key->strokes.back().result->bodyLine;
    mAnimation.begin(character->skeleton, mStrokeStart);
    Pose ignored;
    mAnimationSolver.solve(*character, stroke, mStrokeStart, primary, ignored, mAnimation.recorder());
    mAnimation.finish(mDocument->pose());
    mAnimationClock.start();
    mAnimationTicks.start();
}

void SketchCanvas::tickAnimation()
{
    const double elapsed = static_cast<double>(mAnimationClock.isValid() ? mAnimationClock.elapsed() : 1e9);
    if (!mAnimation.playing(elapsed))
        mAnimationTicks.stop();
    markMotion();
    mPoseDirty = true;
    markOverlayDirty();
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
        mTabletDown = true;
        beginStroke(event->position(), event->pressure());
        break;
    case QEvent::TabletMove:
        if (!mTabletDown) {
            event->ignore();
            return;
        }
        extendStroke(event->position(), event->pressure());
        break;
    case QEvent::TabletRelease:
        if (!mTabletDown) {
            event->ignore();
            return;
        }
        mTabletDown = false;
        finishStroke(event->modifiers() & Qt::ShiftModifier);
        break;
    default:
        event->ignore();
        return;
    }
    event->accept();
}

} // namespace linea
