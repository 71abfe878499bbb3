#pragma once
// The open document: the core project, its character, the current frame and pose, the undo stack.

#include "character/character.h"
#include "project/project.h"
#include "skeleton/skeleton.h"

#include <QObject>

#include <memory>

class QUndoStack;

namespace linea {

/**
 * Owns the core Project and the loaded Character. Views read it and listen to its signals; they
 * never change it directly (changes come from the application and, later, undo commands).
 */
class Document : public QObject
{
    Q_OBJECT

public:
    explicit Document(QObject *parent = nullptr);
    ~Document() override;

    const Project &project() const { return mProject; }
    /** The loaded character, or nullptr before one is set. */
    const Character *character() const { return mCharacter.get(); }
    const Pose &pose() const { return mPose; }
    int currentFrame() const { return mCurrentFrame; }
    QUndoStack *undoStack() const { return mUndoStack; }

    /** Replaces the character (and the project's character spec); the pose goes to rest. */
    void setCharacter(Character character);
    void setPose(Pose pose);
    void setCurrentFrame(int frame);

signals:
    void characterChanged();
    void poseChanged();
    void currentFrameChanged(int frame);

private:
    Project mProject;
    std::unique_ptr<Character> mCharacter;
    Pose mPose;
    int mCurrentFrame = 0;
    QUndoStack *mUndoStack;
};

} // namespace linea
