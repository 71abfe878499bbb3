#include "setfloorcommand.h"

#include "commandids.h"
#include "document.h"

#include <QCoreApplication>

namespace linea {

SetFloorCommand::SetFloorCommand(Document *document, bool floor) : mDocument(document), mFloor(floor)
{
    setText(floor ? QCoreApplication::translate("SetFloorCommand", "Floor Limits the Pose")
                  : QCoreApplication::translate("SetFloorCommand", "No Floor Limit"));
}

int SetFloorCommand::id() const
{
    return commandId(CommandId::SetFloor);
}

void SetFloorCommand::apply(bool floor)
{
    mDocument->projectForEdit().floor = floor;
    emit mDocument->floorChanged(floor);
    mDocument->projectEdited();
}

void SetFloorCommand::redo()
{
    if (alreadyApplied())
        return;
    if (mDocument->project().floor == mFloor) {
        setObsolete(true); // nothing to change, nothing to undo
        return;
    }
    apply(mFloor);
}

void SetFloorCommand::undo()
{
    apply(!mFloor);
}

} // namespace linea
