#include "poseedits.h"

#include "actions.h"
#include "dialogs/breakdowndialog.h"
#include "document.h"

#include "anim/breakdown.h"
#include "anim/keyframeops.h"
#include "anim/posedata.h"
#include "coremessages.h"
#include "skeleton/mirrormap.h"

#include <QAction>
#include <QWidget>

#include <cmath>

namespace linea {

PoseEdits::PoseEdits(Document *document, Actions *actions, QWidget *dialogParent)
    : QObject(dialogParent), mDocument(document), mActions(actions), mDialogParent(dialogParent)
{
    connect(actions->copyPose(), &QAction::triggered, this, &PoseEdits::copyPose);
    connect(actions->pastePose(), &QAction::triggered, this, [this] { pastePose(false); });
    connect(actions->pasteMirroredPose(), &QAction::triggered, this, [this] { pastePose(true); });
    connect(actions->mirrorPose(), &QAction::triggered, this, &PoseEdits::mirrorPose);
    connect(actions->insertBreakdown(), &QAction::triggered, this, &PoseEdits::chooseBreakdown);
    connect(actions->markBreakdown(), &QAction::triggered, this, &PoseEdits::markBreakdown);
    connect(document, &Document::projectChanged, this, &PoseEdits::syncMarkBreakdown);
    connect(document, &Document::currentFrameChanged, this, &PoseEdits::syncMarkBreakdown);
    syncMarkBreakdown();
    for (QAction *preset : actions->breakdownPresets())
        connect(preset, &QAction::triggered, this,
                [this, preset] { insertBreakdown(preset->data().toDouble()); });
}

PoseEdits::~PoseEdits() = default;

void PoseEdits::syncMarkBreakdown()
{
    const Keyframe *key = keyframeAt(mDocument->project(), mDocument->currentFrame());
    QAction *mark = mActions->markBreakdown();
    mark->setEnabled(key != nullptr);
    mark->setChecked(key && key->breakdown);
}

void PoseEdits::markBreakdown(bool breakdown)
{
    const int frame = mDocument->currentFrame();
    if (!keyframeAt(mDocument->project(), frame)) {
        syncMarkBreakdown();
        emit message(tr("There is no keyframe on frame %1 to mark.").arg(frame));
        return;
    }
    const QString refused = mDocument->setBreakdown(frame, breakdown);
    syncMarkBreakdown(); // a refused edit leaves the key as it was: so does the check mark
    report(refused, breakdown ? tr("The key on frame %1 is a breakdown.").arg(frame)
                              : tr("The breakdown on frame %1 is a key again.").arg(frame));
}

BreakdownDialog *PoseEdits::breakdownDialog() const
{
    return mDialog;
}

QString PoseEdits::frameText(int frame, bool added) const
{
    return added ? tr("frame %1 (new keyframe)").arg(frame) : tr("frame %1").arg(frame);
}

namespace {

/** Core's refusals start in lower case ("no keys on both sides…"); the status bar shows sentences. */
QString sentence(QString text)
{
    if (!text.isEmpty())
        text[0] = text[0].toUpper();
    return text;
}

} // namespace

void PoseEdits::report(const QString &refused, const QString &done)
{
    emit message(refused.isEmpty() ? done : sentence(refused));
}

void PoseEdits::copyPose()
{
    const Character *character = mDocument->character();
    if (!character) {
        emit message(tr("There is no character to copy a pose from."));
        return;
    }
    const int frame = mDocument->currentFrame();
    mCopied = toPoseData(character->skeleton, mDocument->poseAt(frame));
    mCopiedFrame = frame;
    mActions->pastePose()->setEnabled(true);
    mActions->pasteMirroredPose()->setEnabled(true);
    const int joints = character->skeleton.size();
    emit message(tr("Copied the pose of frame %1 (%n joint(s)).", nullptr, joints).arg(frame));
}

void PoseEdits::pastePose(bool mirrored)
{
    if (!mCopied) {
        emit message(tr("There is no copied pose to paste: copy one first (Ctrl+C)."));
        return;
    }
    const int frame = mDocument->currentFrame();
    const bool adding = findKeyframe(mDocument->project(), frame) < 0;
    const QString refused = mDocument->pastePose(*mCopied, mirrored);
    const QString where = frameText(frame, adding);
    report(refused, mirrored
                        ? tr("Pasted the pose of frame %1, mirrored, on %2.").arg(mCopiedFrame).arg(where)
                        : tr("Pasted the pose of frame %1 on %2.").arg(mCopiedFrame).arg(where));
}

void PoseEdits::mirrorPose()
{
    const Character *character = mDocument->character();
    const int frame = mDocument->currentFrame();
    const bool adding = findKeyframe(mDocument->project(), frame) < 0;
    const QString refused = mDocument->mirrorPose();
    const int pairs = character ? mirrorMap(character->skeleton, character->humanoid).pairCount() : 0;
    report(refused, tr("Mirrored the pose on %1: %n left-right joint pair(s) swapped.", nullptr, pairs)
                        .arg(frameText(frame, adding)));
}

void PoseEdits::insertBreakdown(double favour)
{
    const int frame = mDocument->currentFrame();
    const bool adding = findKeyframe(mDocument->project(), frame) < 0;
    const Project &p = mDocument->project();
    const auto neighbours = breakdownNeighbours(p, frame);
    const int previous = neighbours ? p.keyframes[neighbours->previous].frame : -1;
    const int next = neighbours ? p.keyframes[neighbours->next].frame : -1;
    const QString refused = mDocument->insertBreakdown(favour);
    if (!refused.isEmpty()) {
        emit message(sentence(refused));
        return;
    }
    mLastFavour = favour;
    //: %1 the favour in percent, %2 the frame, %3 and %4 the frames of the keys before and after it
    emit message(tr("Inserted a %1 % breakdown on %2, between frames %3 and %4.")
                     .arg(std::lround(favour * 100))
                     .arg(frameText(frame, adding))
                     .arg(previous)
                     .arg(next));
}

void PoseEdits::chooseBreakdown()
{
    const int frame = mDocument->currentFrame();
    const auto neighbours = breakdownNeighbours(mDocument->project(), frame);
    if (!neighbours) {
        emit message(sentence(coreMessage(neighbours.message())));
        return;
    }
    if (mDialog)
        mDialog->close();
    const Project &p = mDocument->project();
    auto *dialog =
        new BreakdownDialog(p.keyframes[neighbours->previous].frame, p.keyframes[neighbours->next].frame,
                            frame, mLastFavour, mDialogParent);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    mDialog = dialog;
    auto preview = [this](double favour) {
        if (auto pose = mDocument->breakdownPreview(favour))
            mDocument->setPose(*pose); // shown only: the project changes on OK
    };
    connect(dialog, &BreakdownDialog::favourChanged, this, preview);
    connect(dialog, &QDialog::accepted, this, [this, dialog] { insertBreakdown(dialog->favour()); });
    connect(dialog, &QDialog::rejected, this,
            [this, frame] { mDocument->setPose(mDocument->poseAt(frame)); });
    preview(dialog->favour());
    dialog->open();
}

} // namespace linea
