#include "actions.h"

#include <QAction>
#include <QKeySequence>

namespace linea {

Actions::Actions(QObject *parent) : QObject(parent)
{
    mQuit = makeAction(tr("&Quit"), QKeySequence::Quit);
    mNewProject = makeAction(tr("&New"), QKeySequence::New);
    mOpenProject = makeAction(tr("&Open…"), QKeySequence::Open);
    mSaveProject = makeAction(tr("&Save"), QKeySequence::Save);
    // Not QKeySequence::SaveAs: without a desktop's key theme (Xvfb, a bare X session) it has no
    // key at all, and Ctrl+Shift+S is the one every desktop gives it (issue 28, item 19).
    mSaveProjectAs = makeAction(tr("Save &As…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    // Not QKeySequence::Close either: some key themes give it Ctrl+F4 alone (issue 28, item 19).
    mCloseProject = makeAction(tr("&Close"), QKeySequence(Qt::CTRL | Qt::Key_W));
    mExportAnimation = makeAction(tr("&Export Animation…"), QKeySequence(Qt::CTRL | Qt::Key_E));
    mPreferences = makeAction(tr("&Preferences…"), QKeySequence::Preferences);
    mFrameCharacter = makeAction(tr("&Frame Character"), Qt::Key_F);
    mFollowCharacter = makeAction(tr("Follo&w Character"), QKeySequence(Qt::SHIFT | Qt::Key_F));
    mFollowCharacter->setCheckable(true);
    mFollowCharacter->setToolTip(tr("Keep the character in view while playing or scrubbing: the view moves "
                                    "with its root (Shift+F)"));
    mImportCharacter = makeAction(tr("&Import Character…"), QKeySequence(Qt::CTRL | Qt::Key_I));
    mSecondaryLine = makeAction(tr("Secondary &Line"), Qt::Key_S);
    mSecondaryLine->setCheckable(true);
    mSecondaryLine->setIconText(tr("Secondary"));
    mSecondaryLine->setToolTip(tr("Draw secondary lines (arms, legs) that keep the spine and root (S, or Shift + drag)"));
    mFloorLimit = makeAction(tr("Floor &Limits the Pose"), QKeySequence(Qt::CTRL | Qt::Key_G));
    mFloorLimit->setCheckable(true);
    mFloorLimit->setChecked(true);
    mFloorLimit->setToolTip(tr("No joint goes below the floor when a stroke is solved; turn it off for a "
                               "character on a ledge or a rig that does not stand (Ctrl+G)"));
    mPinJoint = makeAction(tr("&Pin Joint Under Cursor"), Qt::Key_P);
    mPinJoint->setToolTip(tr("Pin or unpin the joint under the cursor on this keyframe: the next strokes hold it "
                             "where it is (P, or Ctrl + click the joint)"));
    createTimelineActions();
    createPoseActions();
    createHelpActions();
    createCanvasActions();
    createShotCameraActions();
    mViewPresets = {
        {ViewPreset::Front, makeAction(tr("F&ront"), Qt::Key_1)},
        {ViewPreset::Side, makeAction(tr("&Side"), Qt::Key_2)},
        {ViewPreset::Back, makeAction(tr("&Back"), Qt::Key_3)},
        {ViewPreset::Top, makeAction(tr("&Top"), Qt::Key_4)},
        {ViewPreset::ThreeQuarter, makeAction(tr("Three-&Quarter"), Qt::Key_5)},
    };
}

void Actions::createTimelineActions()
{
    mRemoveLastStroke = makeAction(tr("Remove &Last Stroke"), QKeySequence(Qt::CTRL | Qt::Key_Backspace));
    mInsertKeyframe = makeAction(tr("&Insert Keyframe"), Qt::Key_I);
    mDeleteKeyframes = makeAction(tr("&Delete Keyframes"), QKeySequence::Delete);
    mDuplicateKeyframe = makeAction(tr("D&uplicate Keyframe"), QKeySequence(Qt::CTRL | Qt::Key_D));
    mPlayPause = makeAction(tr("&Play"), Qt::Key_Space);
    mPlayPause->setCheckable(true);
    mPlayPause->setObjectName(QStringLiteral("play")); // MainWindow::startPlayback finds it by name
    mPlayPause->setToolTip(tr("Play / pause (Space)"));
    mLoop = makeAction(tr("&Loop"), QKeySequence(Qt::CTRL | Qt::Key_L));
    mLoop->setCheckable(true);
    mLoop->setChecked(true);
    mFirstFrame = makeAction(tr("&First Frame"), Qt::Key_Home);
    mLastFrame = makeAction(tr("La&st Frame"), Qt::Key_End);
    mPreviousFrame = makeAction(tr("P&revious Frame"), Qt::Key_Left);
    mNextFrame = makeAction(tr("&Next Frame"), Qt::Key_Right);
    mPreviousKeyframe = makeAction(tr("Previous &Keyframe"), QKeySequence(Qt::ALT | Qt::Key_Left));
    mNextKeyframe = makeAction(tr("Next K&eyframe"), QKeySequence(Qt::ALT | Qt::Key_Right));
}

void Actions::createPoseActions()
{
    mCopyPose = makeAction(tr("&Copy Pose"), QKeySequence::Copy);
    mCopyPose->setToolTip(tr("Copy the pose of the current frame (Ctrl+C)"));
    mPastePose = makeAction(tr("P&aste Pose"), QKeySequence::Paste);
    mPastePose->setToolTip(tr("Put the copied pose on the current frame, adding a keyframe there if it has none "
                              "(Ctrl+V)"));
    mPastePose->setEnabled(false);
    mPasteMirroredPose = makeAction(tr("Paste &Mirrored"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V));
    mPasteMirroredPose->setToolTip(tr("Put the copied pose on the current frame with left and right swapped, "
                                      "as half a walk cycle later (Ctrl+Shift+V)"));
    mPasteMirroredPose->setEnabled(false);
    mMirrorPose = makeAction(tr("Mirror P&ose"), Qt::Key_M);
    mMirrorPose->setToolTip(tr("Swap left and right in the current frame's pose, in the character's own "
                               "left-right plane (M)"));
    mInsertBreakdown = makeAction(tr("Insert &Breakdown…"), Qt::Key_B);
    mInsertBreakdown->setToolTip(tr("Add a key between the keys before and after the current frame, favouring "
                                    "one of them (B; Alt+1, Alt+2, Alt+3 for 25, 50, 75 %)"));
    const std::pair<int, Qt::Key> presets[] = {{25, Qt::Key_1}, {50, Qt::Key_2}, {75, Qt::Key_3}};
    for (const auto &[percent, key] : presets) {
        //: %1 is a percentage (25, 50 or 75): how far the breakdown's pose goes towards the next key
        QAction *action = makeAction(tr("Breakdown %1 %").arg(percent), QKeySequence(Qt::ALT | key));
        action->setData(percent / 100.0);
        mBreakdownPresets.push_back(action);
    }
    mMarkBreakdown = makeAction(tr("Mar&k as Breakdown"), QKeySequence(Qt::SHIFT | Qt::Key_B));
    mMarkBreakdown->setCheckable(true);
    mMarkBreakdown->setEnabled(false);
    mMarkBreakdown->setToolTip(tr("Mark the current frame's key as a breakdown, or as a key again: only how "
                                  "the timeline shows it changes (Shift+B)"));
}

void Actions::createHelpActions()
{
    mKeyboardShortcuts = makeAction(tr("&Keyboard Shortcuts…"), QKeySequence(Qt::CTRL | Qt::Key_Slash));
    mDocumentation = makeAction(tr("Linea &Documentation"), QKeySequence::HelpContents);
    mAbout = makeAction(tr("&About Linea"), {});
    mAbout->setMenuRole(QAction::AboutRole);
    mAboutQt = makeAction(tr("About &Qt"), {});
    mAboutQt->setMenuRole(QAction::AboutQtRole);
}

QList<QAction *> Actions::all() const
{
    return findChildren<QAction *>(QString(), Qt::FindDirectChildrenOnly);
}

void Actions::createCanvasActions()
{
    mShowLineOfAction = makeAction(tr("Show &Line of Action"), {});
    mShowLineOfAction->setCheckable(true);
    mShowLineOfAction->setChecked(true);
    mShowStrokeHistory = makeAction(tr("Show Stroke &History"), {});
    mShowStrokeHistory->setCheckable(true);
    mOnionSkin = makeAction(tr("&Onion Skin"), {});
    mOnionSkin->setCheckable(true);
    mLoadReferenceImage = makeAction(tr("Load &Reference Image…"), {});
    mLoadFrameReferenceImage = makeAction(tr("Load Reference Image for This &Frame…"), {});
    mReferenceImageOpacity = makeAction(tr("Reference Image &Opacity…"), {});
    mRemoveReferenceImage = makeAction(tr("Remove Reference Image"), {});
}

void Actions::createShotCameraActions()
{
    mShotCamera = makeAction(tr("Shot Ca&mera"), Qt::Key_0);
    mShotCamera->setIconText(tr("Shot"));
    mShotCamera->setToolTip(tr("Back to the shot camera, the view the shot is seen from (0)"));
    mShotCamera->setEnabled(false);
    mSetShotCamera = makeAction(tr("Set Shot &Camera"), QKeySequence(Qt::CTRL | Qt::Key_0));
    mSetShotCamera->setToolTip(tr("Make the current view the shot camera: turn the view for depth and come "
                                  "back to it with 0 (Ctrl+0)"));
    mClearShotCamera = makeAction(tr("Clear Shot Camera"), {});
    mClearShotCamera->setEnabled(false);
    mPlayFromShotCamera = makeAction(tr("&Play From Shot Camera"), {});
    mPlayFromShotCamera->setCheckable(true);
    mPlayFromShotCamera->setToolTip(tr("Starting playback moves the view to the shot camera"));
}

std::vector<QAction *> Actions::playbackActions() const
{
    return {mPlayPause, mLoop, mFirstFrame, mLastFrame, mPreviousFrame, mNextFrame, mPreviousKeyframe,
            mNextKeyframe};
}

QAction *Actions::makeAction(const QString &text, const QKeySequence &shortcut)
{
    auto *action = new QAction(text, this);
    action->setShortcut(shortcut);
    return action;
}

void Actions::setPlaying(bool playing)
{
    mPlayPause->setChecked(playing);
    mPlayPause->setText(playing ? tr("&Pause") : tr("&Play"));
}

} // namespace linea
