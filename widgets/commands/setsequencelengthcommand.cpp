#include "setsequencelengthcommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"

#include "anim/keyframeops.h"

#include <QCoreApplication>

namespace linea {

SetSequenceLengthCommand::SetSequenceLengthCommand(Document *document, int length)
    : mDocument(document), mLength(length)
{
    setText(QCoreApplication::translate("SetSequenceLengthCommand", "Set Length to %n Frame(s)", nullptr, length));
}

int SetSequenceLengthCommand::id() const
{
    return commandId(CommandId::SetSequenceLength);
}

void SetSequenceLengthCommand::apply(int length)
{
    setSequenceLength(mDocument->projectForEdit(), length);
    emit mDocument->sequenceChanged();
    mDocument->projectEdited();
}

void SetSequenceLengthCommand::redo()
{
    if (alreadyApplied())
        return;
    Project &project = mDocument->projectForEdit();
    auto old = setSequenceLength(project, mLength);
    if (!old || *old == mLength) {
        if (!old)
            mDocument->refuse(coreMessage(old.message()));
        setObsolete(true);
        return;
    }
    mOld = *old;
    emit mDocument->sequenceChanged();
    mDocument->projectEdited();
}

void SetSequenceLengthCommand::undo()
{
    apply(mOld);
}

bool SetSequenceLengthCommand::mergeWith(const QUndoCommand *other)
{
    const auto *next = static_cast<const SetSequenceLengthCommand *>(other);
    if (next->mDocument != mDocument)
        return false;
    if (!next->isObsolete()) { // a refused change changed nothing
        mLength = next->mLength;
        setText(next->text());
    }
    setObsolete(mLength == mOld);
    return true;
}

} // namespace linea
