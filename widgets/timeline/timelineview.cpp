#include "timeline/timelineview.h"

#include "document.h"

#include "anim/keyframeops.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QResizeEvent>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace linea {

namespace {
constexpr double kKeyHitRadius = 7;
constexpr double kDragThreshold = 4;
} // namespace

TimelineView::TimelineView(Document *document, QWidget *parent) : QWidget(parent), mDocument(document)
{
    setMouseTracking(false);
    setFocusPolicy(Qt::ClickFocus);
    setToolTip(tr("Click or drag in the ruler to scrub; drag keys to retime them. Segments: blue "
                  "smooth, purple ease in / out, green linear, dashed orange step. Small cyan keys "
                  "are breakdowns."));
    auto repaint = [this] { update(); };
    connect(document, &Document::currentFrameChanged, this, [this](int frame) {
        ensureVisible(frame);
        update();
    });
    connect(document, &Document::projectChanged, this, repaint);
    connect(document, &Document::sequenceChanged, this, &TimelineView::refit);
    connect(document, &Document::keyframeMoved, this, &TimelineView::onKeyframeMoved);
    connect(document, &Document::keyframesChanged, this, &TimelineView::pruneSelection);
    connect(document, &Document::projectReset, this, [this] {
        setSelectedFrames({});
        mFit = true; // a new project is shown whole
        mScroll = 0;
        refit();
    });
}

QSize TimelineView::sizeHint() const
{
    return {800, kRulerHeight + kTrackHeight + 4};
}

QSize TimelineView::minimumSizeHint() const
{
    return {200, kRulerHeight + kTrackHeight + 4};
}

double TimelineView::frameX(int frame) const
{
    return kMargin + (frame + 0.5) * mPixelsPerFrame - mScroll;
}

int TimelineView::frameAt(double x) const
{
    return static_cast<int>(std::floor((x - kMargin + mScroll) / mPixelsPerFrame));
}

double TimelineView::fitPixelsPerFrame() const
{
    const double usable = std::max(width() - 2.0 * kMargin, 1.0);
    return std::min(usable / std::max(mDocument->project().length, 1), kMaxPixelsPerFrame);
}

double TimelineView::sequenceEndX() const
{
    return frameX(mDocument->project().length) - mPixelsPerFrame / 2;
}

double TimelineView::maxScroll() const
{
    const double usable = std::max(width() - 2.0 * kMargin, 1.0);
    return std::max(0.0, mDocument->project().length * mPixelsPerFrame - usable);
}

void TimelineView::setScroll(double pixels)
{
    pixels = std::clamp(pixels, 0.0, maxScroll());
    if (pixels == mScroll)
        return;
    mScroll = pixels;
    emit scrollChanged();
    update();
}

void TimelineView::setPixelsPerFrame(double ppf, double anchorX)
{
    const double fit = fitPixelsPerFrame();
    ppf = std::clamp(ppf, fit, std::max(fit, kMaxPixelsPerFrame));
    if (anchorX < 0)
        anchorX = frameX(mDocument->currentFrame());
    const double frameUnder = (anchorX - kMargin + mScroll) / mPixelsPerFrame; // keep it under anchorX
    mPixelsPerFrame = ppf;
    mFit = ppf <= fit * (1 + 1e-9);
    mScroll = std::clamp(frameUnder * ppf - (anchorX - kMargin), 0.0, maxScroll());
    emit scrollChanged();
    update();
}

void TimelineView::refit()
{
    if (mFit)
        mPixelsPerFrame = fitPixelsPerFrame();
    else
        mPixelsPerFrame = std::max(mPixelsPerFrame, fitPixelsPerFrame());
    mScroll = std::clamp(mScroll, 0.0, maxScroll());
    emit scrollChanged();
    update();
}

void TimelineView::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    refit();
}

void TimelineView::ensureVisible(int frame)
{
    const double x = frameX(frame);
    if (x < kMargin)
        setScroll(mScroll + x - kMargin - mPixelsPerFrame);
    else if (x > width() - kMargin)
        setScroll(mScroll + x - (width() - kMargin) + mPixelsPerFrame);
}

void TimelineView::setSelectedFrames(const std::vector<int> &frames)
{
    std::set<int> selection(frames.begin(), frames.end());
    if (selection == mSelection)
        return;
    mSelection = std::move(selection);
    emit selectionChanged();
    update();
}

std::vector<int> TimelineView::selectionOrCurrent() const
{
    if (!mSelection.empty())
        return selectedFrames();
    if (findKeyframe(mDocument->project(), mDocument->currentFrame()) >= 0)
        return {mDocument->currentFrame()};
    return {};
}

void TimelineView::onKeyframeMoved(int from, int to)
{
    // Commands move keys in an order where they never collide, so following one at a time works.
    if (mSelection.erase(from)) {
        mSelection.insert(to);
        emit selectionChanged();
    }
    if (mAnchor == from)
        mAnchor = to;
}

void TimelineView::pruneSelection()
{
    const Project &project = mDocument->project();
    const size_t before = mSelection.size();
    std::erase_if(mSelection, [&](int frame) { return findKeyframe(project, frame) < 0; });
    if (mSelection.size() != before)
        emit selectionChanged();
    update();
}

int TimelineView::keyAt(QPointF pos) const
{
    if (pos.y() < kRulerHeight)
        return -1;
    int best = -1;
    double bestDistance = kKeyHitRadius;
    for (const Keyframe &key : mDocument->project().keyframes) {
        const double d = std::abs(frameX(key.frame) - pos.x());
        if (d <= bestDistance) {
            best = key.frame;
            bestDistance = d;
        }
    }
    return best;
}

void TimelineView::report(const QString &message)
{
    if (!message.isEmpty())
        emit editRefused(message);
}

void TimelineView::scrubTo(double x)
{
    mDocument->setCurrentFrame(frameAt(x)); // the Document clamps it to the sequence
}

void TimelineView::pressKey(int frame, Qt::KeyboardModifiers mods)
{
    std::set<int> selection = mSelection;
    if (mods & Qt::ShiftModifier && mAnchor >= 0) {
        for (const Keyframe &key : mDocument->project().keyframes)
            if (key.frame >= std::min(mAnchor, frame) && key.frame <= std::max(mAnchor, frame))
                selection.insert(key.frame);
    } else if (mods & Qt::ControlModifier) {
        if (!selection.erase(frame))
            selection.insert(frame);
        mAnchor = frame;
    } else {
        if (!selection.count(frame))
            selection = {frame};
        mAnchor = frame;
        mDocument->setCurrentFrame(frame);
    }
    setSelectedFrames({selection.begin(), selection.end()});
}

void TimelineView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    mPressPos = event->position();
    const int key = keyAt(mPressPos);
    if (key >= 0) {
        pressKey(key, event->modifiers());
        mDrag = mSelection.count(key) ? Drag::Keys : Drag::None;
        mDragFrame = frameAt(mPressPos.x());
        mDragApplied = 0;
        mDragId = mDocument->newDragId();
    } else if (mPressPos.y() < kRulerHeight) {
        mDrag = Drag::Scrub;
        scrubTo(mPressPos.x());
    } else {
        mDrag = Drag::RubberBand;
        mRubberBand = QRectF();
        if (!(event->modifiers() & (Qt::ControlModifier | Qt::ShiftModifier)))
            setSelectedFrames({});
        scrubTo(mPressPos.x());
    }
}

void TimelineView::dragKeys(double x)
{
    const int wanted = frameAt(x) - mDragFrame;
    if (wanted == mDragApplied || mSelection.empty())
        return;
    // Live retiming: each step is a command of this drag's id, merged into one undo step.
    const QString refused = mDocument->moveKeyframes(selectedFrames(), wanted - mDragApplied, mDragId);
    if (refused.isEmpty())
        mDragApplied = wanted; // a refused step (taken frame, out of range) keeps the last good one
}

void TimelineView::updateRubberBand(QPointF pos)
{
    mRubberBand = QRectF(mPressPos, pos).normalized();
    std::vector<int> frames;
    for (const Keyframe &key : mDocument->project().keyframes)
        if (mRubberBand.left() <= frameX(key.frame) && frameX(key.frame) <= mRubberBand.right())
            frames.push_back(key.frame);
    setSelectedFrames(frames);
    update();
}

void TimelineView::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    switch (mDrag) {
    case Drag::Scrub:
        scrubTo(pos.x());
        break;
    case Drag::Keys:
        dragKeys(pos.x());
        break;
    case Drag::RubberBand:
        if ((pos - mPressPos).manhattanLength() >= kDragThreshold)
            updateRubberBand(pos);
        break;
    case Drag::None:
        break;
    }
}

void TimelineView::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    mDrag = Drag::None;
    mRubberBand = QRectF();
    update();
}

void TimelineView::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (event->modifiers() & Qt::ControlModifier) {
        setPixelsPerFrame(mPixelsPerFrame * std::pow(1.25, steps), event->position().x());
    } else {
        const double dx = event->angleDelta().x() ? event->angleDelta().x() / 120.0 : steps;
        setScroll(mScroll - dx * 60);
    }
    event->accept();
}

QString TimelineView::contactTip(QPointF pos) const
{
    const auto &keys = mDocument->project().keyframes;
    for (const LimbLock &lock : mDocument->limbLocks()) {
        if (!contactBar(lock).adjusted(0, -1, 0, 1).contains(pos))
            continue;
        const int from = keys[lock.segment].frame, to = keys[lock.segment + 1].frame;
        switch (lock.extremity) {
        case Extremity::LeftFoot:
            return tr("Left foot planted from frame %1 to %2: it stays where both keys put it")
                .arg(from)
                .arg(to);
        case Extremity::RightFoot:
            return tr("Right foot planted from frame %1 to %2: it stays where both keys put it")
                .arg(from)
                .arg(to);
        case Extremity::LeftHand:
            return tr("Left hand planted from frame %1 to %2: it stays where both keys put it")
                .arg(from)
                .arg(to);
        default:
            return tr("Right hand planted from frame %1 to %2: it stays where both keys put it")
                .arg(from)
                .arg(to);
        }
    }
    return {};
}

bool TimelineView::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        auto *help = static_cast<QHelpEvent *>(event);
        if (const QString tip = contactTip(help->pos()); !tip.isEmpty()) {
            QToolTip::showText(help->globalPos(), tip, this);
            return true;
        }
        const Keyframe *key = keyframeAt(mDocument->project(), keyAt(help->pos()));
        if (key && key->breakdown) {
            QToolTip::showText(help->globalPos(),
                               tr("Breakdown on frame %1: a pose between the keys either side (Edit > "
                                  "Insert Breakdown)")
                                   .arg(key->frame),
                               this);
            return true;
        }
    }
    return QWidget::event(event);
}

} // namespace linea
