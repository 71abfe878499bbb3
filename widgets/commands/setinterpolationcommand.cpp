#include "setinterpolationcommand.h"

#include "commandids.h"
#include "coremessages.h"
#include "document.h"

#include "anim/keyframeops.h"

#include <QCoreApplication>

#include <algorithm>

namespace linea {

QString interpolationName(Interpolation interpolation)
{
    switch (interpolation) {
    case Interpolation::Linear:
        return QCoreApplication::translate("Interpolation", "Linear");
    case Interpolation::Step:
        return QCoreApplication::translate("Interpolation", "Step");
    case Interpolation::EaseIn:
        return QCoreApplication::translate("Interpolation", "Ease In");
    case Interpolation::EaseOut:
        return QCoreApplication::translate("Interpolation", "Ease Out");
    case Interpolation::EaseInOut:
        return QCoreApplication::translate("Interpolation", "Ease In-Out");
    case Interpolation::Smooth:
        break;
    }
    return QCoreApplication::translate("Interpolation", "Smooth");
}

QString interpolationHint(Interpolation interpolation)
{
    switch (interpolation) {
    case Interpolation::Linear:
        return QCoreApplication::translate("Interpolation", "Constant speed to the next key");
    case Interpolation::Step:
        return QCoreApplication::translate("Interpolation", "Hold this pose until the next key");
    case Interpolation::EaseIn:
        return QCoreApplication::translate("Interpolation", "Start slowly from this key, then speed up");
    case Interpolation::EaseOut:
        return QCoreApplication::translate("Interpolation", "Slow down into the next key");
    case Interpolation::EaseInOut:
        return QCoreApplication::translate("Interpolation", "Start slowly and slow down into the next key");
    case Interpolation::Smooth:
        break;
    }
    return QCoreApplication::translate("Interpolation", "A smooth curve through the neighbouring keys");
}

SetInterpolationCommand::SetInterpolationCommand(Document *document, std::vector<int> frames,
                                                 Interpolation interpolation)
    : mDocument(document), mFrames(std::move(frames)), mInterpolation(interpolation)
{
    std::sort(mFrames.begin(), mFrames.end());
    mFrames.erase(std::unique(mFrames.begin(), mFrames.end()), mFrames.end());
    setText(QCoreApplication::translate("SetInterpolationCommand", "Set Interpolation to %1")
                .arg(interpolationName(interpolation)));
}

int SetInterpolationCommand::id() const
{
    return commandId(CommandId::SetInterpolation);
}

void SetInterpolationCommand::redo()
{
    if (alreadyApplied())
        return;
    Project &project = mDocument->projectForEdit();
    mOld.clear();
    bool changes = false;
    for (int frame : mFrames) {
        auto old = setKeyframeInterpolation(project, frame, mInterpolation);
        if (!old) { // all or none
            for (size_t i = 0; i < mOld.size(); ++i)
                setKeyframeInterpolation(project, mFrames[i], mOld[i]);
            mDocument->refuse(coreMessage(old.message()));
            setObsolete(true);
            return;
        }
        changes = changes || *old != mInterpolation;
        mOld.push_back(*old);
    }
    if (!changes) { // already so: no undo step
        setObsolete(true);
        return;
    }
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

void SetInterpolationCommand::undo()
{
    Project &project = mDocument->projectForEdit();
    for (size_t i = 0; i < mOld.size(); ++i)
        setKeyframeInterpolation(project, mFrames[i], mOld[i]);
    emit mDocument->keyframesChanged();
    mDocument->projectEdited();
}

} // namespace linea
