#include "setshotcameracommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"

#include "project/projectio.h"
#include "view/shotcamera.h"

#include <QCoreApplication>

namespace linea {

namespace {
bool sameShot(const std::optional<ShotCamera> &a, const std::optional<ShotCamera> &b)
{
    if (!a || !b)
        return a.has_value() == b.has_value();
    return isShotView(*a, b->camera) && a->viewport.width == b->viewport.width &&
           a->viewport.height == b->viewport.height;
}
} // namespace

SetShotCameraCommand::SetShotCameraCommand(Document *document, std::optional<ShotCamera> shot)
    : mDocument(document), mShot(std::move(shot))
{
    setText(mShot ? QCoreApplication::translate("SetShotCameraCommand", "Set Shot Camera")
                  : QCoreApplication::translate("SetShotCameraCommand", "Clear Shot Camera"));
}

int SetShotCameraCommand::id() const
{
    return commandId(CommandId::SetShotCamera);
}

void SetShotCameraCommand::put(const std::optional<ShotCamera> &shot)
{
    mDocument->projectForEdit().shotCamera = shot;
    emit mDocument->shotCameraChanged();
    mDocument->projectEdited();
}

void SetShotCameraCommand::redo()
{
    if (alreadyApplied())
        return;
    mBefore = mDocument->project().shotCamera;
    // Checked like a loaded file would be, so a saved project always reads back.
    Project check;
    check.shotCamera = mShot;
    if (Status valid = validateProject(check); !valid || sameShot(mShot, mBefore)) {
        if (!valid)
            mDocument->refuse(coreMessage(valid.message()));
        setObsolete(true); // refused, or nothing to change and nothing to undo
        return;
    }
    put(mShot);
}

void SetShotCameraCommand::undo()
{
    put(mBefore);
}

} // namespace linea
