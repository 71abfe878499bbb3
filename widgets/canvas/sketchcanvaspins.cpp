// SketchCanvas, pins: the joint under the cursor, and pinning it on the current keyframe with
// Ctrl + click or the P key (issue 13, "Pins"). The document's undo command does the edit.
#include "canvas/sketchcanvas.h"

#include "document.h"

#include "anim/keyframeops.h"
#include "anim/pinops.h"

#include <QCursor>

namespace linea {

namespace {
constexpr double kPickPx = 14.0; ///< how near a joint the cursor must be to pick it
} // namespace

int SketchCanvas::jointAt(QPointF at) const
{
    const std::vector<Vec3> joints = shownJoints(shownSkinning());
    const Camera cam = camera();
    const Viewport view = viewport();
    int best = -1;
    double bestDistance = kPickPx;
    for (int j = 0; j < static_cast<int>(joints.size()); ++j) {
        const double d = (projectToPixels(cam, view, joints[j]) - Vec2(at.x(), at.y())).norm();
        if (d <= bestDistance) { // ties go to the later joint: the child at a zero-length bone's tip
            bestDistance = d;
            best = j;
        }
    }
    return best;
}

void SketchCanvas::hoverJoint(QPointF at)
{
    const int joint = mDocument->character() ? jointAt(at) : -1;
    if (joint == mHoveredJoint)
        return;
    mHoveredJoint = joint;
    markOverlayDirty();
}

void SketchCanvas::leaveEvent(QEvent *event)
{
    if (mHoveredJoint >= 0) {
        mHoveredJoint = -1;
        markOverlayDirty();
    }
    QWidget::leaveEvent(event);
}

void SketchCanvas::togglePinAt(QPointF at)
{
    const Character *character = mDocument->character();
    const int joint = character ? jointAt(at) : -1;
    if (joint < 0) {
        emit strokeRefused(
            tr("No joint under the cursor to pin: point at a joint, then Ctrl + click or press P"));
        return;
    }
    const std::string &name = character->skeleton.names[joint];
    if (const QString refused = mDocument->togglePin(name); !refused.isEmpty())
        emit strokeRefused(refused);
    else { // what the edit did, as every edit says (issue 28, item 9)
        const Keyframe *key = keyframeAt(mDocument->project(), mDocument->currentFrame());
        const bool pinned = key && findPin(key->pins, name);
        emit statusMessage(pinned ? tr("Pinned %1 where it is on this key").arg(QString::fromStdString(name))
                                  : tr("Unpinned %1").arg(QString::fromStdString(name)));
    }
    hoverJoint(at);
    markOverlayDirty();
}

void SketchCanvas::togglePinUnderCursor()
{
    togglePinAt(mapFromGlobal(QCursor::pos()));
}

} // namespace linea
