// TimelineView's painting, in small const helpers as in Pencil2D's TimeLineCells.
#include "timeline/timelineview.h"

#include "timeline/rulerscale.h"
#include "document.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

QColor segmentColour(Interpolation mode)
{
    switch (mode) {
    case Interpolation::Linear:
        return QColor(90, 170, 90);
    case Interpolation::Step:
        return QColor(220, 140, 50);
    case Interpolation::EaseIn:
    case Interpolation::EaseOut:
    case Interpolation::EaseInOut:
        return QColor(160, 100, 210);
    case Interpolation::Smooth:
        break;
    }
    return QColor(80, 140, 220);
}

/** The segment's timing drawn from (x0, bottom) to (x1, top): flat where it moves slowly. */
QPainterPath timingCurve(Interpolation mode, double x0, double x1, double bottom, double top)
{
    QPainterPath path;
    path.moveTo(x0, bottom);
    const double mid = (x0 + x1) / 2;
    switch (mode) {
    case Interpolation::EaseIn: // u²
        path.quadTo(mid, bottom, x1, top);
        break;
    case Interpolation::EaseOut: // 2u - u²
        path.quadTo(mid, top, x1, top);
        break;
    case Interpolation::EaseInOut: // 3u² - 2u³
        path.cubicTo(x0 + (x1 - x0) / 3, bottom, x1 - (x1 - x0) / 3, top, x1, top);
        break;
    default: // smooth: an S between the keys
        path.cubicTo(mid, bottom, mid, top, x1, top);
        break;
    }
    return path;
}

} // namespace

QColor TimelineView::keyColour(const Keyframe &key)
{
    if (key.breakdown)
        return kBreakdownColour;
    return key.strokes.empty() ? QColor(170, 170, 170) : QColor(235, 235, 235);
}

void TimelineView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    paintBackground(p);
    paintRuler(p);
    paintSegments(p);
    paintContacts(p);
    paintKeys(p);
    paintCursor(p);
    paintRubberBand(p);
}

void TimelineView::paintBackground(QPainter &p) const
{
    const QPalette &pal = palette();
    p.fillRect(rect(), pal.color(QPalette::Base));
    p.fillRect(QRect(0, 0, width(), kRulerHeight), pal.color(QPalette::Window));
    // Frames past the end of the sequence are greyed: keys cannot go there.
    const double end = sequenceEndX();
    if (end < width())
        p.fillRect(QRectF(end, kRulerHeight, width() - end, height() - kRulerHeight),
                   pal.color(QPalette::AlternateBase).darker(115));
    p.setPen(pal.color(QPalette::Mid));
    p.drawLine(0, kRulerHeight, width(), kRulerHeight);
}

void TimelineView::paintRuler(QPainter &p) const
{
    const Project &project = mDocument->project();
    const int labelStep = rulerLabelStep(mPixelsPerFrame, project.fps);
    const int tickStep = rulerTickStep(labelStep, mPixelsPerFrame);
    const int second = std::max(1, static_cast<int>(std::lround(project.fps)));
    const int first = std::max(0, frameAt(0) - frameAt(0) % tickStep);
    const int last = std::min(project.length - 1, frameAt(width()) + 1);
    const QColor text = palette().color(QPalette::WindowText);
    QFont font = p.font();
    font.setPointSizeF(std::max(6.0, font.pointSizeF() * 0.8));
    p.setFont(font);
    // The last frame is numbered too, so the ruler ends where the sequence does with the number
    // the frame label shows; a regular label that would run into it is left out instead.
    const int end = project.length - 1;
    const double endX = frameX(end);
    const QString endText = QString::number(end);
    const double endLeft = endX - p.fontMetrics().horizontalAdvance(endText) - 4;
    const bool endShown = endX <= width() && endX >= 0;
    for (int f = first; f <= last; f += tickStep) {
        const double x = frameX(f);
        const bool labelled = f % labelStep == 0;
        const int tick = f % second == 0 ? 10 : labelled ? 7 : 3; // seconds stand out
        p.setPen(text);
        p.drawLine(QPointF(x, kRulerHeight - tick), QPointF(x, kRulerHeight));
        const QString number = QString::number(f);
        const bool clashes = endShown && f != end && x + 2 + p.fontMetrics().horizontalAdvance(number) + 4 > endLeft;
        if (labelled && !clashes && f != end)
            p.drawText(QPointF(x + 2, kRulerHeight - 10), number);
    }
    if (endShown) {
        p.drawLine(QPointF(endX, kRulerHeight - 7), QPointF(endX, kRulerHeight));
        p.drawText(QRectF(endLeft, 0, endX - endLeft, kRulerHeight - 10), Qt::AlignRight | Qt::AlignBottom, endText);
    }
}

void TimelineView::paintSegments(QPainter &p) const
{
    const auto &keys = mDocument->project().keyframes;
    const double y = trackY();
    p.setRenderHint(QPainter::Antialiasing);
    for (size_t i = 0; i + 1 < keys.size(); ++i) {
        const double x0 = frameX(keys[i].frame), x1 = frameX(keys[i + 1].frame);
        const Interpolation mode = keys[i].interpolation;
        QPen pen(segmentColour(mode), 3);
        if (mode == Interpolation::Step) {
            // A hold, then a jump at the next key: a dashed line with a riser.
            pen.setStyle(Qt::DashLine);
            pen.setWidth(2);
            p.setPen(pen);
            p.drawLine(QPointF(x0, y - 5), QPointF(x1, y - 5));
            p.drawLine(QPointF(x1, y - 5), QPointF(x1, y + 5));
        } else if (mode == Interpolation::Linear) {
            p.setPen(pen);
            p.drawLine(QPointF(x0, y + 5), QPointF(x1, y - 5));
        } else {
            p.setPen(pen);
            p.setBrush(Qt::NoBrush);
            p.drawPath(timingCurve(mode, x0, x1, y + 5, y - 5));
        }
    }
}

QRectF TimelineView::contactBar(const LimbLock &lock) const
{
    const auto &keys = mDocument->project().keyframes;
    if (lock.segment < 0 || static_cast<size_t>(lock.segment) + 1 >= keys.size())
        return {};
    // One lane a limb under the track, feet first: left foot, right foot, left hand, right hand.
    const int lane = lock.extremity == Extremity::LeftFoot    ? 0
                     : lock.extremity == Extremity::RightFoot ? 1
                     : lock.extremity == Extremity::LeftHand  ? 2
                                                              : 3;
    const double x0 = frameX(keys[lock.segment].frame), x1 = frameX(keys[lock.segment + 1].frame);
    return QRectF(x0, trackY() + 7 + 2.5 * lane, x1 - x0, 2); // under the key markers, inside the track
}

void TimelineView::paintContacts(QPainter &p) const
{
    for (const LimbLock &lock : mDocument->limbLocks()) {
        const bool foot = lock.extremity == Extremity::LeftFoot || lock.extremity == Extremity::RightFoot;
        p.fillRect(contactBar(lock), foot ? QColor(150, 110, 60) : QColor(120, 90, 160));
    }
}

void TimelineView::paintKeys(QPainter &p) const
{
    const double y = trackY();
    const QColor selected = palette().color(QPalette::Highlight);
    for (const Keyframe &key : mDocument->project().keyframes) {
        const double x = frameX(key.frame);
        if (x < -10 || x > width() + 10)
            continue;
        const bool isSelected = mSelection.count(key.frame) > 0;
        // Breakdowns, as in Blender's dope sheet: smaller, and cyan rather than grey or white.
        const double r = (key.breakdown ? 4 : 6) + (isSelected ? 1 : 0);
        QPolygonF diamond({QPointF(x, y - r), QPointF(x + r, y), QPointF(x, y + r), QPointF(x - r, y)});
        p.setPen(QPen(isSelected ? selected.darker(150) : QColor(40, 40, 40), isSelected ? 2 : 1));
        p.setBrush(isSelected ? selected : keyColour(key));
        p.drawPolygon(diamond);
    }
}

void TimelineView::paintCursor(QPainter &p) const
{
    const int frame = mDocument->currentFrame();
    const double x = frameX(frame);
    const QColor red(220, 50, 50);
    p.setPen(QPen(red, 2));
    p.drawLine(QPointF(x, 0), QPointF(x, height()));
    const QString label = QString::number(frame);
    const QRectF box(x - 14, 0, 28, 13);
    p.setBrush(red);
    p.drawRoundedRect(box, 3, 3);
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignCenter, label);
}

void TimelineView::paintRubberBand(QPainter &p) const
{
    if (mRubberBand.isNull())
        return;
    QColor fill = palette().color(QPalette::Highlight);
    fill.setAlpha(50);
    p.setPen(palette().color(QPalette::Highlight));
    p.setBrush(fill);
    p.drawRect(mRubberBand);
}

} // namespace linea
