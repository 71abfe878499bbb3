#include "addstrokecommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"
#include "keyframestate.h"

#include "anim/keyframeops.h"
#include "anim/strokeops.h"

#include <QCoreApplication>

namespace linea {

AddStrokeCommand::AddStrokeCommand(Document *document, int frame, Stroke stroke)
    : mDocument(document), mFrame(frame), mStroke(std::move(stroke))
{
    setText(QCoreApplication::translate("AddStrokeCommand", "Draw Stroke"));
}

int AddStrokeCommand::id() const
{
    return commandId(CommandId::AddStroke);
}

void AddStrokeCommand::redo()
{
    if (alreadyApplied())
        return;
    if (mAfter) {
        putKeyframe(mDocument, mFrame, mAfter);
        return;
    }
    // appendStroke and addKeyframe change nothing when they fail, so edit the project in place
    // (no copy of a possibly large project per stroke) and only undo our own keyframe insertion.
    Project &project = mDocument->projectForEdit();
    const int index = findKeyframe(project, mFrame);
    if (index >= 0)
        mBefore = project.keyframes[index];
    if (index < 0) {
        Keyframe key;
        key.frame = mFrame;
        if (auto added = addKeyframe(project, key); !added) {
            mDocument->refuse(coreMessage(added.message()));
            setObsolete(true);
            return;
        }
    }
    auto solved = appendStroke(project, *mDocument->character(), mFrame, mStroke, mDocument->strokeSolver());
    if (!solved) {
        if (index < 0)
            removeKeyframe(project, mFrame);
        mDocument->refuse(coreMessage(solved.message()));
        setObsolete(true); // QUndoStack::push drops it: a refused stroke is no undo step
        return;
    }
    mAfter = project.keyframes[findKeyframe(project, mFrame)];
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

void AddStrokeCommand::undo()
{
    putKeyframe(mDocument, mFrame, mBefore);
}

} // namespace linea
