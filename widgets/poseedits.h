#pragma once
// Edit > Copy Pose, Paste Pose, Paste Mirrored, Mirror Pose and the breakdowns, wired to the document.

#include "project/project.h"

#include <QObject>
#include <QPointer>

#include <optional>

class QWidget;

namespace linea {

class Actions;
class BreakdownDialog;
class Document;

/**
 * The pose actions of the current frame: keeps the copied pose (by joint name, so it pastes on
 * another character's joints of the same names), enables the paste actions once there is one,
 * and turns each action into a Document edit. Every outcome, done or refused, is a status line.
 */
class PoseEdits : public QObject
{
    Q_OBJECT

public:
    PoseEdits(Document *document, Actions *actions, QWidget *dialogParent);
    ~PoseEdits() override;

    bool hasCopiedPose() const { return mCopied.has_value(); }

    void copyPose();
    void pastePose(bool mirrored);
    void mirrorPose();
    /** Inserts a breakdown at the current frame with `favour` (0..1). */
    void insertBreakdown(double favour);
    /** Marks the current frame's key as a breakdown or a plain key. */
    void markBreakdown(bool breakdown);
    /** Opens the favour dialog (window-modal), previewing the pose on the canvas as it moves. */
    void chooseBreakdown();
    /** The open favour dialog, or nullptr. */
    BreakdownDialog *breakdownDialog() const;

signals:
    /** What happened, or why not: for the status bar. */
    void message(const QString &text);

private:
    void report(const QString &refused, const QString &done);
    /** Mark as Breakdown follows the current frame's key: enabled on a key, checked on a breakdown. */
    void syncMarkBreakdown();
    /** "frame 12" or "frame 12 (new keyframe)". */
    QString frameText(int frame, bool added) const;

    Document *mDocument;
    Actions *mActions;
    QWidget *mDialogParent;
    std::optional<PoseData> mCopied;
    int mCopiedFrame = 0;
    double mLastFavour = 0.5;
    QPointer<BreakdownDialog> mDialog;
};

} // namespace linea
