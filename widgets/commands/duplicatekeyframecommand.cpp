#include "duplicatekeyframecommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"

#include "anim/keyframeops.h"

#include <QCoreApplication>

namespace linea {

DuplicateKeyframeCommand::DuplicateKeyframeCommand(Document *document, int from, int to)
    : mDocument(document), mFrom(from), mTo(to)
{
    setText(QCoreApplication::translate("DuplicateKeyframeCommand", "Duplicate Keyframe to Frame %1").arg(to));
}

int DuplicateKeyframeCommand::id() const
{
    return commandId(CommandId::DuplicateKeyframe);
}

void DuplicateKeyframeCommand::redo()
{
    if (alreadyApplied())
        return;
    if (auto copied = duplicateKeyframe(mDocument->projectForEdit(), mFrom, mTo); !copied) {
        mDocument->refuse(coreMessage(copied.message()));
        setObsolete(true);
        return;
    }
    emit mDocument->keyframeAdded(mTo);
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

void DuplicateKeyframeCommand::undo()
{
    emit mDocument->keyframeAboutToBeRemoved(mTo);
    removeKeyframe(mDocument->projectForEdit(), mTo);
    emit mDocument->keyframeRemoved(mTo);
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

} // namespace linea
