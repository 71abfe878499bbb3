#include "setinterpolationcommand.h"

#include "commandids.h"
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
    case Interpolation::Smooth:
        break;
    }
    return QCoreApplication::translate("Interpolation", "Smooth");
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
            mDocument->refuse(QString::fromStdString(old.message()));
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
