#pragma once
// Every menu and toolbar action of the application, created and named in one place.

#include "view/orbitcamera.h"

#include <QList>
#include <QObject>

#include <utility>
#include <vector>

class QAction;

namespace linea {

/** The application's QActions with their texts and shortcuts; windows only wire and place them. */
class Actions : public QObject
{
    Q_OBJECT

public:
    explicit Actions(QObject *parent = nullptr);

    QAction *quit() const { return mQuit; }
    // File menu
    QAction *newProject() const { return mNewProject; }
    QAction *closeProject() const { return mCloseProject; }
    QAction *openProject() const { return mOpenProject; }
    QAction *saveProject() const { return mSaveProject; }
    QAction *saveProjectAs() const { return mSaveProjectAs; }
    QAction *exportAnimation() const { return mExportAnimation; }
    QAction *preferences() const { return mPreferences; }
    QAction *frameCharacter() const { return mFrameCharacter; }
    /** Checkable: the view follows the character's root while playing or scrubbing (a view setting). */
    QAction *followCharacter() const { return mFollowCharacter; }
    QAction *importCharacter() const { return mImportCharacter; }
    /** Checkable: new strokes are secondary lines (SketchTool::setSecondary). */
    QAction *secondaryLine() const { return mSecondaryLine; }
    /** Checkable: no joint goes below the floor when a stroke is solved (Project::floor). */
    QAction *floorLimit() const { return mFloorLimit; }
    /** P: pins or unpins the joint under the cursor on the current keyframe (SketchCanvas). */
    QAction *pinJoint() const { return mPinJoint; }
    // Edit menu: keyframes and strokes (the timeline acts on its selection, else the current frame)
    QAction *removeLastStroke() const { return mRemoveLastStroke; }
    QAction *insertKeyframe() const { return mInsertKeyframe; }
    QAction *deleteKeyframes() const { return mDeleteKeyframes; }
    QAction *duplicateKeyframe() const { return mDuplicateKeyframe; }
    // Edit menu: whole poses on the current frame (widgets/poseedits.h wires them)
    QAction *copyPose() const { return mCopyPose; }
    /** Disabled until a pose is copied. */
    QAction *pastePose() const { return mPastePose; }
    QAction *pasteMirroredPose() const { return mPasteMirroredPose; }
    QAction *mirrorPose() const { return mMirrorPose; }
    /** Opens the favour slider (a live preview on the canvas). */
    QAction *insertBreakdown() const { return mInsertBreakdown; }
    /** Breakdowns at a fixed favour (25, 50, 75 %), each with the favour as its data(). */
    const std::vector<QAction *> &breakdownPresets() const { return mBreakdownPresets; }
    /** Checkable: the current frame's key is a breakdown; disabled on a frame without a key. */
    QAction *markBreakdown() const { return mMarkBreakdown; }
    // Playback menu
    /** Checkable: checked while playing. */
    QAction *playPause() const { return mPlayPause; }
    /** Play / Pause shows what it will do: Pause while the sequence plays (issue 28, item 10). */
    void setPlaying(bool playing);
    /** Checkable: playback loops at the end of the sequence. */
    QAction *loop() const { return mLoop; }
    QAction *firstFrame() const { return mFirstFrame; }
    QAction *lastFrame() const { return mLastFrame; }
    QAction *previousFrame() const { return mPreviousFrame; }
    QAction *nextFrame() const { return mNextFrame; }
    QAction *previousKeyframe() const { return mPreviousKeyframe; }
    QAction *nextKeyframe() const { return mNextKeyframe; }
    // Help menu
    QAction *keyboardShortcuts() const { return mKeyboardShortcuts; }
    QAction *documentation() const { return mDocumentation; }
    QAction *about() const { return mAbout; }
    QAction *aboutQt() const { return mAboutQt; }
    /** Every action this object owns (Help > Keyboard Shortcuts lists them), in creation order. */
    QList<QAction *> all() const;
    /** The playback actions in menu order. */
    std::vector<QAction *> playbackActions() const;
    // View menu: canvas overlays and the reference image (canvas/canvasactions.h wires them)
    /** Checkable: the solved body line and its fitted curve over the character. */
    QAction *showLineOfAction() const { return mShowLineOfAction; }
    /** Checkable: the keyframe's earlier strokes, faded. */
    QAction *showStrokeHistory() const { return mShowStrokeHistory; }
    /** Checkable: ghosts of the neighbouring keyframes. */
    QAction *onionSkin() const { return mOnionSkin; }
    QAction *loadReferenceImage() const { return mLoadReferenceImage; }
    QAction *loadFrameReferenceImage() const { return mLoadFrameReferenceImage; }
    QAction *referenceImageOpacity() const { return mReferenceImageOpacity; }
    QAction *removeReferenceImage() const { return mRemoveReferenceImage; }
    // View menu: the shot camera (canvas/shotcameraactions.h wires them)
    /** Ctrl+0: stores the current view as the project's shot camera (an undo step). */
    QAction *setShotCamera() const { return mSetShotCamera; }
    /** 0: moves the view to the shot camera (a view action, no undo step); disabled without one. */
    QAction *shotCamera() const { return mShotCamera; }
    /** Removes the project's shot camera (an undo step); disabled without one. */
    QAction *clearShotCamera() const { return mClearShotCamera; }
    /** Checkable: starting playback moves the view to the shot camera (a view setting). */
    QAction *playFromShotCamera() const { return mPlayFromShotCamera; }
    /** The view presets in menu order, each with its preset. */
    const std::vector<std::pair<ViewPreset, QAction *>> &viewPresets() const { return mViewPresets; }

private:
    QAction *makeAction(const QString &text, const QKeySequence &shortcut);
    void createTimelineActions();
    void createHelpActions();
    void createCanvasActions();
    void createPoseActions();
    void createShotCameraActions();

    QAction *mQuit;
    QAction *mNewProject;
    QAction *mCloseProject;
    QAction *mOpenProject;
    QAction *mSaveProject;
    QAction *mSaveProjectAs;
    QAction *mExportAnimation;
    QAction *mPreferences;
    QAction *mFrameCharacter;
    QAction *mFollowCharacter;
    QAction *mImportCharacter;
    QAction *mSecondaryLine;
    QAction *mFloorLimit;
    QAction *mPinJoint;
    std::vector<std::pair<ViewPreset, QAction *>> mViewPresets;
    QAction *mShowLineOfAction;
    QAction *mShowStrokeHistory;
    QAction *mOnionSkin;
    QAction *mLoadReferenceImage;
    QAction *mLoadFrameReferenceImage;
    QAction *mReferenceImageOpacity;
    QAction *mRemoveReferenceImage;
    QAction *mSetShotCamera;
    QAction *mShotCamera;
    QAction *mClearShotCamera;
    QAction *mPlayFromShotCamera;
    QAction *mRemoveLastStroke;
    QAction *mInsertKeyframe;
    QAction *mDeleteKeyframes;
    QAction *mDuplicateKeyframe;
    QAction *mCopyPose;
    QAction *mPastePose;
    QAction *mPasteMirroredPose;
    QAction *mMirrorPose;
    QAction *mInsertBreakdown;
    std::vector<QAction *> mBreakdownPresets;
    QAction *mMarkBreakdown;
    QAction *mPlayPause;
    QAction *mLoop;
    QAction *mFirstFrame;
    QAction *mLastFrame;
    QAction *mPreviousFrame;
    QAction *mNextFrame;
    QAction *mPreviousKeyframe;
    QAction *mNextKeyframe;
    QAction *mKeyboardShortcuts;
    QAction *mDocumentation;
    QAction *mAbout;
    QAction *mAboutQt;
};

} // namespace linea
