#include "movekeyframescommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"

#include "anim/keyframeops.h"

#include <QCoreApplication>

#include <algorithm>

namespace linea {

MoveKeyframesCommand::MoveKeyframesCommand(Document *document, std::vector<int> frames, int delta, int dragId)
    : mDocument(document), mFrames(std::move(frames)), mDelta(delta), mDragId(dragId)
{
    std::sort(mFrames.begin(), mFrames.end());
    mFrames.erase(std::unique(mFrames.begin(), mFrames.end()), mFrames.end());
    updateText();
}

void MoveKeyframesCommand::updateText()
{
    // A plain int: lupdate skips a translate() call whose count is written static_cast<int>(…).
    const int count = int(mFrames.size());
    setText(QCoreApplication::translate("MoveKeyframesCommand", "Move %n Keyframe(s)", nullptr, count));
}

int MoveKeyframesCommand::id() const
{
    return commandId(CommandId::MoveKeyframes);
}

std::vector<int> MoveKeyframesCommand::movedFrames() const
{
    std::vector<int> moved = mFrames;
    for (int &frame : moved)
        frame += mDelta;
    return moved;
}

Status MoveKeyframesCommand::shift(const std::vector<int> &frames, int delta)
{
    // Moving right, the last key goes first (and the first one first moving left), so a selected
    // key never lands on another selected key that has not moved yet.
    std::vector<int> order = frames;
    if (delta > 0)
        std::reverse(order.begin(), order.end());
    Project &project = mDocument->projectForEdit();
    for (size_t i = 0; i < order.size(); ++i) {
        if (auto moved = moveKeyframe(project, order[i], order[i] + delta); !moved) {
            for (size_t k = i; k-- > 0;) // all or none: put back what already moved
                moveKeyframe(project, order[k] + delta, order[k]);
            return moved.error();
        }
    }
    for (int frame : order)
        emit mDocument->keyframeMoved(frame, frame + delta);
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
    return {};
}

void MoveKeyframesCommand::redo()
{
    if (alreadyApplied())
        return;
    if (mDelta == 0) {
        setObsolete(true);
        return;
    }
    if (Status s = shift(mFrames, mDelta); !s) {
        mDocument->refuse(coreMessage(s.message()));
        setObsolete(true);
    }
}

void MoveKeyframesCommand::undo()
{
    shift(movedFrames(), -mDelta);
}

bool MoveKeyframesCommand::mergeWith(const QUndoCommand *other)
{
    const auto *next = static_cast<const MoveKeyframesCommand *>(other);
    // A refused step of the drag (obsolete) changed nothing: absorb it, keep the step we have.
    if (mDragId == 0 || next->mDragId != mDragId || next->mDocument != mDocument)
        return false;
    if (next->isObsolete())
        return true;
    if (next->mFrames != movedFrames())
        return false;
    mDelta += next->mDelta;
    if (mDelta == 0)
        setObsolete(true); // dragged back: QUndoStack drops the step
    return true;
}

} // namespace linea
