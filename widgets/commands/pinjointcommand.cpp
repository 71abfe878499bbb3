#include "pinjointcommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"
#include "keyframestate.h"

#include "anim/keyframeops.h"
#include "anim/pinops.h"

#include <QCoreApplication>

namespace linea {

PinJointCommand::PinJointCommand(Document *document, int frame, JointPin pin, bool pinning)
    : mDocument(document), mFrame(frame), mPin(std::move(pin)), mPinning(pinning)
{
    const QString joint = QString::fromStdString(mPin.joint);
    setText(pinning ? QCoreApplication::translate("PinJointCommand", "Pin %1").arg(joint)
                    : QCoreApplication::translate("PinJointCommand", "Unpin %1").arg(joint));
}

PinJointCommand *PinJointCommand::pin(Document *document, Keyframe key, JointPin pin)
{
    auto *command = new PinJointCommand(document, key.frame, std::move(pin), true);
    command->mNewKey = std::move(key);
    return command;
}

PinJointCommand *PinJointCommand::unpin(Document *document, int frame, std::string joint)
{
    return new PinJointCommand(document, frame, JointPin{std::move(joint), Vec3::Zero()}, false);
}

int PinJointCommand::id() const
{
    return commandId(CommandId::PinJoint);
}

void PinJointCommand::redo()
{
    if (alreadyApplied())
        return;
    if (mAfter) {
        putKeyframe(mDocument, mFrame, mAfter);
        return;
    }
    Project &project = mDocument->projectForEdit();
    const int index = findKeyframe(project, mFrame);
    if (index >= 0)
        mBefore = project.keyframes[index];
    if (index < 0 && mPinning) {
        if (auto added = addKeyframe(project, mNewKey); !added) {
            mDocument->refuse(coreMessage(added.message()));
            setObsolete(true);
            return;
        }
    }
    std::string refused;
    if (mPinning) {
        if (auto pinned = setPin(project, mFrame, mPin); !pinned)
            refused = pinned.message();
    } else if (auto unpinned = removePin(project, mFrame, mPin.joint); !unpinned) {
        refused = unpinned.message();
    }
    if (!refused.empty()) {
        if (index < 0 && mPinning)
            removeKeyframe(project, mFrame);
        mDocument->refuse(coreMessage(refused));
        setObsolete(true);
        return;
    }
    mAfter = project.keyframes[findKeyframe(project, mFrame)];
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

void PinJointCommand::undo()
{
    putKeyframe(mDocument, mFrame, mBefore);
}

} // namespace linea
