#include "document.h"

#include "commands/addstrokecommand.h"

#include "anim/keyframeops.h"
#include "anim/sampler.h"
#include "anim/strokeops.h"

#include <QUndoStack>

namespace linea {

Document::Document(QObject *parent) : QObject(parent), mUndoStack(new QUndoStack(this))
{
}

Document::~Document() = default;

void Document::setCharacter(Character character)
{
    mCharacter = std::make_unique<Character>(std::move(character));
    mProject.character = mCharacter->spec;
    mPose = Pose::rest(mCharacter->skeleton);
    emit characterChanged();
    emit poseChanged();
}

void Document::setPose(Pose pose)
{
    mPose = std::move(pose);
    emit poseChanged();
}

void Document::setCurrentFrame(int frame)
{
    if (frame == mCurrentFrame)
        return;
    mCurrentFrame = frame;
    emit currentFrameChanged(frame);
    projectEdited();
}

QString Document::addStroke(Stroke stroke)
{
    if (!mCharacter)
        return tr("There is no character to pose.");
    mLastRefusal.clear();
    // push() runs redo(); a refused stroke makes the command obsolete and push() drops it.
    mUndoStack->push(new AddStrokeCommand(this, mCurrentFrame, std::move(stroke)));
    return mLastRefusal;
}

void Document::projectEdited()
{
    if (mCharacter) {
        const Skeleton &sk = mCharacter->skeleton;
        const int index = findKeyframe(mProject, mCurrentFrame);
        if (index >= 0) {
            mPose = keyframeFinalPose(mProject, sk, index);
        } else if (auto sequence = bakeProject(sk, mProject, nullptr)) {
            mPose = samplePose(*sequence, mCurrentFrame);
        } else {
            mPose = Pose::rest(sk);
        }
    }
    emit projectChanged();
    emit poseChanged();
}

} // namespace linea
