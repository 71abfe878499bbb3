#include "removelaststrokecommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"

#include "anim/keyframeops.h"
#include "anim/strokeops.h"

#include <QCoreApplication>

namespace linea {

RemoveLastStrokeCommand::RemoveLastStrokeCommand(Document *document, int frame)
    : mDocument(document), mFrame(frame)
{
    setText(QCoreApplication::translate("RemoveLastStrokeCommand", "Remove Last Stroke"));
}

int RemoveLastStrokeCommand::id() const
{
    return commandId(CommandId::RemoveLastStroke);
}

void RemoveLastStrokeCommand::putKeyframe(const Keyframe &keyframe)
{
    Project &project = mDocument->projectForEdit();
    if (const int index = findKeyframe(project, mFrame); index >= 0)
        project.keyframes[index] = keyframe;
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

void RemoveLastStrokeCommand::redo()
{
    if (alreadyApplied())
        return;
    if (mAfter) {
        putKeyframe(*mAfter);
        return;
    }
    Project &project = mDocument->projectForEdit();
    const int index = findKeyframe(project, mFrame);
    if (index >= 0)
        mBefore = project.keyframes[index];
    auto removed = removeLastStroke(project, *mDocument->character(), mFrame, mDocument->strokeSolver());
    if (!removed) { // core changed nothing
        mDocument->refuse(coreMessage(removed.message()));
        setObsolete(true);
        return;
    }
    mAfter = project.keyframes[index];
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

void RemoveLastStrokeCommand::undo()
{
    putKeyframe(*mBefore);
}

} // namespace linea
