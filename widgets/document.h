#pragma once
// The open document: the core project, its character, the current frame and pose, the undo stack.

#include "anim/sampler.h"
#include "character/character.h"
#include "math/worldmapping.h"
#include "project/project.h"
#include "skeleton/skeleton.h"
#include "solve/bodylinechoice.h"

#include <QObject>

#include <map>
#include <string>

#include <memory>
#include <optional>
#include <vector>

class QUndoCommand;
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
    /**
     * Replaces the whole project and its character (New, Open, recovery): clears the undo stack,
     * marks it clean, goes to frame 0 and remembers the file path ("" for an untitled project).
     */
    void resetProject(Project project, Character character, const QString &filePath);
    /** The .linea file the project was loaded from or last saved to; empty when untitled. */
    const QString &filePath() const { return mFilePath; }
    void setFilePath(const QString &filePath);
    void setPose(Pose pose);
    void setCurrentFrame(int frame);

    /**
     * Solves a stroke on the current frame's keyframe (adding the keyframe if there is none) as
     * one undo step. Returns an empty string, or the solver's message when the stroke is refused
     * (nothing changes then).
     */
    QString addStroke(Stroke stroke);

    // Undoable edits, one undo step each. Each returns an empty string, or core's message when
    // the edit is refused (then nothing changes and nothing is pushed on the undo stack).

    /** Removes the current frame's keyframe's last stroke and replays the others. */
    QString removeLastStroke();
    /** Adds a keyframe at frame holding the pose the sequence has there now (so nothing moves). */
    QString addKeyframe(int frame);
    /** Removes the keyframes at frames (all or none). */
    QString removeKeyframes(std::vector<int> frames);
    /**
     * Retimes the keyframes at frames by delta (all or none). Calls with the same non-zero
     * dragId merge into one undo step: a whole mouse drag of keys is undone at once.
     */
    QString moveKeyframes(std::vector<int> frames, int delta, int dragId = 0);
    /** Copies the keyframe at from to the free frame to. */
    QString duplicateKeyframe(int from, int to);
    /** Sets the interpolation of the segments that start at the keyframes at frames. */
    QString setInterpolation(std::vector<int> frames, Interpolation interpolation);
    QString setSequenceLength(int length);
    QString setFps(double fps);
    /** Shows an image behind the character, replacing the image of its scope (image.frame or the whole sequence). */
    QString setReferenceImage(ReferenceImage image);
    /** Removes the reference image of a scope (a frame, or nullopt: the whole sequence). */
    QString removeReferenceImage(std::optional<int> frame);
    /**
     * Puts another character under the project, every keyframe solved again with its strokes, as
     * one undo step; the message says which stroke does not pose it (then nothing changes).
     */
    QString changeCharacter(Character character, std::map<std::string, std::string> humanoidOverride);

    /**
     * The project was saved to filePath (absolute): it becomes the document's file, its character
     * path is now relative to that folder (characterSpec), and the undo stack is clean.
     */
    void markSaved(const QString &filePath, std::string characterSpec);

    /**
     * Pins `joint` where it is in the current pose, on the current frame's keyframe (added at the
     * pose the sequence has there when the frame has none), or unpins it when it is pinned there.
     * The next strokes drawn on that key hold it (issue 13, "Pins").
     */
    QString togglePin(const std::string &joint);
    /** Turns the floor limit of the solve on or off (Project::floor). */
    QString setFloorLimit(bool floor);
    /**
     * Stores the camera the shot is seen from (Project::shotCamera), or clears it (nullopt).
     * Moving the view is no edit: only this is an undo step.
     */
    QString setShotCamera(std::optional<ShotCamera> shot);

    // Whole poses on the current frame (issue 15): a key is added there when it has none, and the
    // key's strokes are kept as replaced history (anim/poseops.h). One undo step each.

    /** Puts a copied pose (joints by name; the ones it does not name at rest) on the current frame. */
    QString pastePose(const PoseData &pose, bool mirrored);
    /** Swaps left and right in the current frame's pose; the key's pins go to the partner joints. */
    QString mirrorPose();
    /** A breakdown key at the current frame, `favour` (0..1) of the way to the next key. */
    QString insertBreakdown(double favour);
    /** Marks the keyframe at frame as a breakdown, or as a plain key (the pose stays). */
    QString setBreakdown(int frame, bool breakdown);
    /** The pose insertBreakdown would give (a preview), or core's refusal in `error`. */
    std::optional<Pose> breakdownPreview(double favour, QString *error = nullptr) const;

    /** The pins of the current frame's keyframe; none between keys. */
    std::vector<JointPin> currentPins() const;
    /** The limbs held planted between keys (the foot lock), for the timeline. */
    std::vector<LimbLock> limbLocks() const;

    /** The frame of the nearest keyframe strictly before / after frame, or -1. */
    int previousKeyframe(int frame) const;
    int nextKeyframe(int frame) const;
    /** The pose the sequence has at frame: the keyframe's pose there, else the sampled one. */
    Pose poseAt(int frame) const;
    /** A fresh id for moveKeyframes' dragId. */
    int newDragId() { return ++mLastDragId; }

    /** For undo commands only: the message of an edit core refused (the command goes obsolete). */
    void refuse(const QString &message) { mLastRefusal = message; }

    /** For undo commands only: the project they edit. Call projectEdited() after each edit. */
    Project &projectForEdit() { return mProject; }
    StrokeSolver &strokeSolver() { return mSolver; }
    /** Re-derives the current pose from the project and tells the views. */
    void projectEdited();
    /**
     * For undo commands only: puts `character` (may be null) in place of the loaded one and returns
     * it. Edit the project for the new rig first; this emits characterChanged, then projectEdited().
     */
    std::unique_ptr<Character> exchangeCharacter(std::unique_ptr<Character> character,
                                                 std::optional<WorldMapping> mapping = std::nullopt);
    /**
     * How world space changed units at the last character change, when the new character was the old
     * one's skeleton again (anim/characterchange.h): a view maps its camera by it, keeping what
     * it showed, instead of framing a new character. Nullopt after any other change.
     */
    const std::optional<WorldMapping> &characterMapping() const { return mCharacterMapping; }

    /** Pushes an edit; returns the message it refused with (see refuse()), or "". */
    QString pushEdit(QUndoCommand *command);

signals:
    void characterChanged();
    void poseChanged();
    void projectChanged();
    void currentFrameChanged(int frame);
    // Emitted by the keyframe commands around their edits; keyframesChanged follows every one.
    void keyframeAdded(int frame);
    void keyframeAboutToBeRemoved(int frame);
    void keyframeRemoved(int frame);
    void keyframeMoved(int from, int to);
    void keyframesChanged();
    /** addStroke solved a stroke on the keyframe at frame (not emitted when it was refused). */
    void strokeAdded(int frame);
    /** The sequence's length or fps changed. */
    void sequenceChanged();
    /** After resetProject: everything may have changed. */
    void projectReset();
    void filePathChanged(const QString &filePath);
    /** Project::floor changed (SetFloorCommand). */
    void floorChanged(bool floor);
    /**
     * Project::shotCamera was set or cleared (SetShotCameraCommand), or moved with a character
     * change (ChangeCharacterCommand); projectReset covers a new project.
     */
    void shotCameraChanged();

private:
    Project mProject;
    std::unique_ptr<Character> mCharacter;
    std::optional<WorldMapping> mCharacterMapping;
    Pose mPose;
    int mCurrentFrame = 0;
    QUndoStack *mUndoStack;
    StrokeSolver mSolver;
    QString mLastRefusal;
    QString mFilePath;

    /** The baked sequence, baked on first use after an edit; nullptr when it does not bake. */
    const BakedSequence *bakedSequence() const;
    void updatePose();
    /** A keyframe at frame holding the pose the sequence has there (what an edit that adds one adds). */
    Keyframe keyframeFor(int frame) const;

    mutable std::optional<BakedSequence> mBaked; ///< cache: scrubbing samples, edits rebake
    mutable bool mBakedValid = false;
    int mLastDragId = 0;
};

} // namespace linea
