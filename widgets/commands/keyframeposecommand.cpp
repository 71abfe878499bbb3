#include "keyframeposecommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"
#include "keyframestate.h"

#include "anim/keyframeops.h"

namespace linea {

KeyframePoseCommand::KeyframePoseCommand(Document *document, int frame, Edit edit, const QString &text)
    : mDocument(document), mFrame(frame), mEdit(std::move(edit))
{
    setText(text);
}

int KeyframePoseCommand::id() const
{
    return commandId(CommandId::KeyframePose);
}

void KeyframePoseCommand::redo()
{
    if (alreadyApplied())
        return;
    if (mAfter) {
        putKeyframe(mDocument, mFrame, mAfter);
        return;
    }
    Project &project = mDocument->projectForEdit();
    if (const Keyframe *key = keyframeAt(project, mFrame))
        mBefore = *key;
    auto edited = mEdit(project); // changes nothing when it fails
    if (!edited) {
        mDocument->refuse(coreMessage(edited.message()));
        setObsolete(true);
        return;
    }
    mAfter = project.keyframes[*edited];
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

void KeyframePoseCommand::undo()
{
    putKeyframe(mDocument, mFrame, mBefore);
}

} // namespace linea
