// TimelineView's key edits and its context menu (insert, delete, duplicate, interpolation).
#include "timeline/timelineview.h"

#include "commands/setinterpolationcommand.h"
#include "document.h"

#include "anim/keyframeops.h"

#include <QActionGroup>
#include <QContextMenuEvent>
#include <QMenu>

namespace linea {

namespace {

/** Where a duplicate of the key at from goes: the current frame if free, else the next free frame. */
int duplicateTarget(const Document &document, int from)
{
    const Project &project = document.project();
    const int current = document.currentFrame();
    if (current != from && findKeyframe(project, current) < 0)
        return current;
    int to = from + 1;
    while (to < project.length && findKeyframe(project, to) >= 0)
        ++to;
    return to; // may be past the end: core refuses it with a message
}

} // namespace

void TimelineView::insertKeyframe(int frame)
{
    const QString refused = mDocument->addKeyframe(frame);
    report(refused);
    if (refused.isEmpty()) {
        setSelectedFrames({frame});
        mDocument->setCurrentFrame(frame);
    }
}

void TimelineView::deleteSelected()
{
    const std::vector<int> frames = selectionOrCurrent();
    if (frames.empty()) {
        report(tr("There is no keyframe here to delete."));
        return;
    }
    report(mDocument->removeKeyframes(frames));
}

void TimelineView::duplicateSelected()
{
    const std::vector<int> frames = selectionOrCurrent();
    if (frames.size() != 1) {
        report(frames.empty() ? tr("There is no keyframe here to duplicate.")
                              : tr("Select a single keyframe to duplicate."));
        return;
    }
    const int to = duplicateTarget(*mDocument, frames.front());
    const QString refused = mDocument->duplicateKeyframe(frames.front(), to);
    report(refused);
    if (refused.isEmpty()) {
        setSelectedFrames({to});
        mDocument->setCurrentFrame(to);
    }
}

void TimelineView::setSelectedInterpolation(Interpolation interpolation)
{
    const std::vector<int> frames = selectionOrCurrent();
    if (frames.empty()) {
        report(tr("Select the keyframes whose segments should change."));
        return;
    }
    report(mDocument->setInterpolation(frames, interpolation));
}

void TimelineView::contextMenuEvent(QContextMenuEvent *event)
{
    const int key = keyAt(event->pos());
    const int frame = std::max(frameAt(event->pos().x()), 0);
    if (key >= 0 && !mSelection.count(key))
        setSelectedFrames({key});
    const bool onKey = !mSelection.empty();

    QMenu menu(this);
    QAction *insert = menu.addAction(tr("&Insert Keyframe at Frame %1").arg(frame));
    insert->setEnabled(key < 0 && frame < mDocument->project().length);
    connect(insert, &QAction::triggered, this, [this, frame] { insertKeyframe(frame); });
    QAction *remove = menu.addAction(tr("&Delete Keyframes"));
    remove->setEnabled(onKey);
    connect(remove, &QAction::triggered, this, &TimelineView::deleteSelected);
    QAction *duplicate = menu.addAction(tr("D&uplicate Keyframe"));
    duplicate->setEnabled(mSelection.size() == 1);
    connect(duplicate, &QAction::triggered, this, &TimelineView::duplicateSelected);

    QMenu *modes = menu.addMenu(tr("Inte&rpolation"));
    modes->setEnabled(onKey);
    auto *group = new QActionGroup(modes);
    modes->setToolTipsVisible(true);
    for (Interpolation mode : kInterpolations) {
        if (mode == Interpolation::Linear)
            modes->addSeparator(); // the curved modes, then linear and step
        QAction *action = modes->addAction(interpolationName(mode));
        action->setToolTip(interpolationHint(mode));
        action->setCheckable(true);
        group->addAction(action);
        bool all = onKey;
        for (int f : mSelection)
            if (const Keyframe *k = keyframeAt(mDocument->project(), f); k && k->interpolation != mode)
                all = false;
        action->setChecked(all);
        connect(action, &QAction::triggered, this, [this, mode] { setSelectedInterpolation(mode); });
    }
    menu.exec(event->globalPos());
}

} // namespace linea
