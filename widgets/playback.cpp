#include "playback.h"

#include "document.h"

#include <algorithm>
#include <cmath>

namespace linea {

Playback::Playback(Document *document, QObject *parent) : QObject(parent), mDocument(document)
{
    mTimer.setTimerType(Qt::PreciseTimer);
    connect(&mTimer, &QTimer::timeout, this, &Playback::tick);
    connect(document, &Document::currentFrameChanged, this, [this] {
        if (isPlaying() && !mShowing)
            restartClock(); // the user scrubbed while playing: play on from there
    });
    connect(document, &Document::sequenceChanged, this, [this] {
        if (isPlaying())
            restartClock();
    });
    connect(document, &Document::projectReset, this, &Playback::pause);
}

void Playback::play()
{
    if (isPlaying())
        return;
    const int last = mDocument->project().length - 1;
    if (mDocument->currentFrame() >= last) // at the end: start again from the top
        show(0);
    mShown = mDropped = 0;
    restartClock();
    emit playingChanged(true);
}

void Playback::restartClock()
{
    mFps = mDocument->project().fps;
    mStartFrame = mDocument->currentFrame();
    mClock.start();
    // Ticks only sample the clock; twice a frame keeps the shown frame at most half a frame late.
    mTimer.start(std::clamp(static_cast<int>(500.0 / mFps), 2, 20));
}

void Playback::pause()
{
    if (!isPlaying())
        return;
    mTimer.stop();
    emit playingChanged(false);
}

void Playback::togglePlay()
{
    isPlaying() ? pause() : play();
}

void Playback::setLoop(bool loop)
{
    mLoop = loop;
}

void Playback::show(int frame)
{
    mShowing = true;
    mDocument->setCurrentFrame(frame);
    mShowing = false;
}

void Playback::tick()
{
    const int length = mDocument->project().length;
    const auto elapsed = static_cast<long long>(std::floor(mClock.nsecsElapsed() * 1e-9 * mFps));
    long long frame = mStartFrame + elapsed;
    if (frame >= length) {
        if (!mLoop) {
            show(length - 1);
            pause();
            return;
        }
        frame %= length;
    }
    const int previous = mDocument->currentFrame();
    if (frame == previous)
        return;
    const int advanced = static_cast<int>((frame - previous + length) % length);
    mDropped += std::max(advanced - 1, 0);
    ++mShown;
    show(static_cast<int>(frame));
}

// Steps and jumps set the frame as a scrub would: while playing, play goes on from there.
void Playback::firstFrame()
{
    mDocument->setCurrentFrame(0);
}

void Playback::lastFrame()
{
    mDocument->setCurrentFrame(mDocument->project().length - 1);
}

void Playback::previousFrame()
{
    mDocument->setCurrentFrame(std::max(mDocument->currentFrame() - 1, 0));
}

void Playback::nextFrame()
{
    mDocument->setCurrentFrame(std::min(mDocument->currentFrame() + 1, mDocument->project().length - 1));
}

void Playback::previousKeyframe()
{
    if (const int frame = mDocument->previousKeyframe(mDocument->currentFrame()); frame >= 0)
        mDocument->setCurrentFrame(frame);
}

void Playback::nextKeyframe()
{
    if (const int frame = mDocument->nextKeyframe(mDocument->currentFrame()); frame >= 0)
        mDocument->setCurrentFrame(frame);
}

} // namespace linea
