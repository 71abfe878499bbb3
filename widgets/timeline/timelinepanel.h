#pragma once
// timeline/: the timeline under the canvas: ruler, keyframe markers, scrubbing, playback bar.

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QScrollBar;
class QSpinBox;
class QToolButton;

namespace linea {

class Actions;
class Document;
class Playback;
class TimelineView;

/**
 * The timeline dock's contents: a bar (play, loop, frame readout, length and fps) over the
 * TimelineView, and the Playback that plays the sequence. bindActions() connects the
 * application's playback and keyframe actions to them.
 */
class TimelinePanel : public QWidget
{
    Q_OBJECT

public:
    explicit TimelinePanel(Document *document, QWidget *parent = nullptr);

    TimelineView *view() const { return mView; }
    Playback *playback() const { return mPlayback; }
    QSpinBox *lengthBox() const { return mLength; }
    QDoubleSpinBox *fpsBox() const { return mFps; }
    QLabel *frameLabel() const { return mFrameLabel; }
    /** Scrolls the view when it is zoomed in (Ctrl + wheel); disabled while the sequence fits. */
    QScrollBar *scrollBar() const { return mScrollBar; }

    /** Wires the playback and keyframe actions of actions to this timeline and its document. */
    void bindActions(Actions *actions);

signals:
    /** An edit core refused, with its message (for the status bar). */
    void editRefused(const QString &message);

private:
    QWidget *makeBar();
    void syncFromDocument();
    void applyLength(int length);
    void applyFps(double fps);
    void syncScrollBar();

    Document *mDocument;
    TimelineView *mView;
    Playback *mPlayback;
    QToolButton *mPlay = nullptr;
    QToolButton *mLoop = nullptr;
    QLabel *mFrameLabel = nullptr;
    QSpinBox *mLength = nullptr;
    QDoubleSpinBox *mFps = nullptr;
    QScrollBar *mScrollBar = nullptr;
};

} // namespace linea
