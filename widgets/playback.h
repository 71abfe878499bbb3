#pragma once
// Playing the document's sequence in real time.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace linea {

class Document;

/**
 * Plays the Document's sequence at its fps by moving its current frame. The frame shown is
 * derived from the time elapsed since play started, not from timer ticks, so a slow frame drops
 * the frames it missed instead of slowing the animation down. Loops (or stops) at the end.
 */
class Playback : public QObject
{
    Q_OBJECT

public:
    explicit Playback(Document *document, QObject *parent = nullptr);

    bool isPlaying() const { return mTimer.isActive(); }
    bool loops() const { return mLoop; }
    /** Frames shown and frames skipped since play started (a skipped frame was never current). */
    int shownFrames() const { return mShown; }
    int droppedFrames() const { return mDropped; }

public slots:
    void play();
    void pause();
    void togglePlay();
    void setLoop(bool loop);
    void firstFrame();
    void lastFrame();
    void previousFrame();
    void nextFrame();
    void previousKeyframe();
    void nextKeyframe();

signals:
    void playingChanged(bool playing);

private:
    void tick();
    /** Restarts the clock from the current frame (after a scrub or an fps change while playing). */
    void restartClock();
    void show(int frame);

    Document *mDocument;
    QTimer mTimer;
    QElapsedTimer mClock;
    int mStartFrame = 0;
    double mFps = 24;
    bool mLoop = true;
    bool mShowing = false; ///< true while we set the current frame ourselves
    int mShown = 0;
    int mDropped = 0;
};

} // namespace linea
