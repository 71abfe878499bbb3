#include "document.h"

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
}

} // namespace linea
