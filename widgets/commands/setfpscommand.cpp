#include "setfpscommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"

#include "anim/keyframeops.h"

#include <QCoreApplication>

namespace linea {

SetFpsCommand::SetFpsCommand(Document *document, double fps) : mDocument(document), mFps(fps)
{
    setText(QCoreApplication::translate("SetFpsCommand", "Set Frame Rate to %1 fps").arg(fps));
}

int SetFpsCommand::id() const
{
    return commandId(CommandId::SetFps);
}

void SetFpsCommand::apply(double fps)
{
    setSequenceFps(mDocument->projectForEdit(), fps);
    emit mDocument->sequenceChanged();
    mDocument->projectEdited();
}

void SetFpsCommand::redo()
{
    if (alreadyApplied())
        return;
    auto old = setSequenceFps(mDocument->projectForEdit(), mFps);
    if (!old || *old == mFps) {
        if (!old)
            mDocument->refuse(coreMessage(old.message()));
        setObsolete(true);
        return;
    }
    mOld = *old;
    emit mDocument->sequenceChanged();
    mDocument->projectEdited();
}

void SetFpsCommand::undo()
{
    apply(mOld);
}

bool SetFpsCommand::mergeWith(const QUndoCommand *other)
{
    const auto *next = static_cast<const SetFpsCommand *>(other);
    if (next->mDocument != mDocument)
        return false;
    if (!next->isObsolete()) { // a refused change changed nothing
        mFps = next->mFps;
        setText(next->text());
    }
    setObsolete(mFps == mOld);
    return true;
}

} // namespace linea
