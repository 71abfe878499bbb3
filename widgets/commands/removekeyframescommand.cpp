#include "removekeyframescommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"

#include "anim/keyframeops.h"

#include <QCoreApplication>

#include <algorithm>

namespace linea {

RemoveKeyframesCommand::RemoveKeyframesCommand(Document *document, std::vector<int> frames)
    : mDocument(document), mFrames(std::move(frames))
{
    std::sort(mFrames.begin(), mFrames.end());
    mFrames.erase(std::unique(mFrames.begin(), mFrames.end()), mFrames.end());
    // A plain int: lupdate skips a translate() call whose count is written static_cast<int>(…).
    const int count = int(mFrames.size());
    setText(QCoreApplication::translate("RemoveKeyframesCommand", "Remove %n Keyframe(s)", nullptr, count));
}

int RemoveKeyframesCommand::id() const
{
    return commandId(CommandId::RemoveKeyframes);
}

void RemoveKeyframesCommand::redo()
{
    if (alreadyApplied())
        return;
    Project &project = mDocument->projectForEdit();
    for (int frame : mFrames)
        if (findKeyframe(project, frame) < 0) { // check all first: remove all or none
            mDocument->refuse(coreMessage(removeKeyframe(project, frame).message()));
            setObsolete(true);
            return;
        }
    mRemoved.clear();
    for (int frame : mFrames) {
        emit mDocument->keyframeAboutToBeRemoved(frame);
        mRemoved.push_back(removeKeyframe(project, frame).value());
        emit mDocument->keyframeRemoved(frame);
    }
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

void RemoveKeyframesCommand::undo()
{
    Project &project = mDocument->projectForEdit();
    for (Keyframe &keyframe : mRemoved) {
        const int frame = keyframe.frame;
        addKeyframe(project, std::move(keyframe));
        emit mDocument->keyframeAdded(frame);
    }
    mRemoved.clear();
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

} // namespace linea
