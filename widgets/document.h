#pragma once
// The open document: the core project, its character, the current frame and pose, the undo stack.

#include "character/character.h"
#include "project/project.h"
#include "skeleton/skeleton.h"
#include "solve/bodylinechoice.h"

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

    /**
     * Solves a stroke on the current frame's keyframe (adding the keyframe if there is none) as
     * one undo step. Returns an empty string, or the solver's message when the stroke is refused
     * (nothing changes then).
     */
    QString addStroke(Stroke stroke);

    /** For undo commands only: the project they edit. Call projectEdited() after each edit. */
    Project &projectForEdit() { return mProject; }
    StrokeSolver &strokeSolver() { return mSolver; }
    /** Re-derives the current pose from the project and tells the views. */
    void projectEdited();

signals:
    void characterChanged();
    void poseChanged();
    void projectChanged();
    void currentFrameChanged(int frame);

private:
    Project mProject;
    std::unique_ptr<Character> mCharacter;
    Pose mPose;
    int mCurrentFrame = 0;
    QUndoStack *mUndoStack;
    StrokeSolver mSolver;
    QString mLastRefusal;

    friend class AddStrokeCommand; // sets mLastRefusal when its stroke is refused
};

} // namespace linea
