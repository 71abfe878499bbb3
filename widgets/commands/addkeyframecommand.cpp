#include "addkeyframecommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"

#include "anim/keyframeops.h"

#include <QCoreApplication>

namespace linea {

AddKeyframeCommand::AddKeyframeCommand(Document *document, Keyframe keyframe)
    : mDocument(document), mKeyframe(std::move(keyframe))
{
    setText(QCoreApplication::translate("AddKeyframeCommand", "Add Keyframe at Frame %1").arg(mKeyframe.frame));
}

int AddKeyframeCommand::id() const
{
    return commandId(CommandId::AddKeyframe);
}

void AddKeyframeCommand::redo()
{
    if (alreadyApplied())
        return;
    if (auto added = addKeyframe(mDocument->projectForEdit(), mKeyframe); !added) {
        mDocument->refuse(coreMessage(added.message()));
        setObsolete(true);
        return;
    }
    emit mDocument->keyframeAdded(mKeyframe.frame);
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

void AddKeyframeCommand::undo()
{
    emit mDocument->keyframeAboutToBeRemoved(mKeyframe.frame);
    removeKeyframe(mDocument->projectForEdit(), mKeyframe.frame);
    emit mDocument->keyframeRemoved(mKeyframe.frame);
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

} // namespace linea
