#include "timeline/timelinepanel.h"

#include "actions.h"
#include "document.h"
#include "playback.h"
#include "timeline/timelineview.h"

#include "anim/keyframeops.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace linea {

TimelinePanel::TimelinePanel(Document *document, QWidget *parent)
    : QWidget(parent), mDocument(document), mView(new TimelineView(document, this)),
      mPlayback(new Playback(document, this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->setSpacing(2);
    layout->addWidget(makeBar());
    layout->addWidget(mView);
    mScrollBar = new QScrollBar(Qt::Horizontal, this);
    layout->addWidget(mScrollBar);
    connect(mView, &TimelineView::scrollChanged, this, &TimelinePanel::syncScrollBar);
    connect(mScrollBar, &QScrollBar::valueChanged, mView, [this](int value) { mView->setScroll(value); });
    connect(mView, &TimelineView::editRefused, this, &TimelinePanel::editRefused);
    connect(document, &Document::currentFrameChanged, this, &TimelinePanel::syncFromDocument);
    connect(document, &Document::projectChanged, this, &TimelinePanel::syncFromDocument);
    connect(document, &Document::sequenceChanged, this, &TimelinePanel::syncFromDocument);
    syncFromDocument();
    syncScrollBar();
}

void TimelinePanel::syncScrollBar()
{
    const QSignalBlocker block(mScrollBar);
    const int max = static_cast<int>(std::ceil(mView->maxScroll()));
    mScrollBar->setRange(0, max);
    mScrollBar->setPageStep(std::max(mView->width(), 1));
    mScrollBar->setSingleStep(std::max(static_cast<int>(mView->pixelsPerFrame()), 1));
    mScrollBar->setValue(static_cast<int>(std::lround(mView->scroll())));
    mScrollBar->setEnabled(max > 0);
}

QWidget *TimelinePanel::makeBar()
{
    auto *bar = new QWidget(this);
    auto *row = new QHBoxLayout(bar);
    row->setContentsMargins(0, 0, 0, 0);
    mPlay = new QToolButton(bar);
    mLoop = new QToolButton(bar);
    mFrameLabel = new QLabel(bar);
    mFrameLabel->setMinimumWidth(190);
    mLength = new QSpinBox(bar);
    mLength->setRange(1, kMaxSequenceLength);
    mLength->setKeyboardTracking(false); // one edit when typing "120", not "1", "12", "120"
    mLength->setSuffix(tr(" frames"));
    mFps = new QDoubleSpinBox(bar);
    mFps->setRange(kMinFps, kMaxFps);
    mFps->setDecimals(3);
    mFps->setKeyboardTracking(false);
    mFps->setSuffix(tr(" fps"));
    row->addWidget(mPlay);
    row->addWidget(mLoop);
    row->addWidget(mFrameLabel);
    row->addStretch(1);
    row->addWidget(new QLabel(tr("Length:"), bar));
    row->addWidget(mLength);
    row->addWidget(new QLabel(tr("Rate:"), bar));
    row->addWidget(mFps);
    connect(mLength, &QSpinBox::valueChanged, this, &TimelinePanel::applyLength);
    connect(mFps, &QDoubleSpinBox::valueChanged, this, &TimelinePanel::applyFps);
    return bar;
}

void TimelinePanel::syncFromDocument()
{
    const Project &project = mDocument->project();
    // Frames are numbered from 0, as in the ruler, the file and linea-cli: say so with the count.
    mFrameLabel->setText(tr("Frame %1 / 0–%2 (%n frame(s))", nullptr, project.length)
                             .arg(mDocument->currentFrame())
                             .arg(project.length - 1));
    if (mLength->value() != project.length) {
        const QSignalBlocker block(mLength);
        mLength->setValue(project.length);
    }
    if (mFps->value() != project.fps) {
        const QSignalBlocker block(mFps);
        mFps->setValue(project.fps);
    }
}

void TimelinePanel::applyLength(int length)
{
    if (const QString refused = mDocument->setSequenceLength(length); !refused.isEmpty()) {
        emit editRefused(refused);
        syncFromDocument(); // show the length the sequence kept
    }
}

void TimelinePanel::applyFps(double fps)
{
    if (const QString refused = mDocument->setFps(fps); !refused.isEmpty()) {
        emit editRefused(refused);
        syncFromDocument();
    }
}

void TimelinePanel::bindActions(Actions *actions)
{
    mPlay->setDefaultAction(actions->playPause());
    mLoop->setDefaultAction(actions->loop());
    mPlayback->setLoop(actions->loop()->isChecked());
    connect(actions->playPause(), &QAction::triggered, mPlayback, &Playback::togglePlay);
    connect(mPlayback, &Playback::playingChanged, actions, &Actions::setPlaying);
    connect(actions->loop(), &QAction::toggled, mPlayback, &Playback::setLoop);
    connect(actions->firstFrame(), &QAction::triggered, mPlayback, &Playback::firstFrame);
    connect(actions->lastFrame(), &QAction::triggered, mPlayback, &Playback::lastFrame);
    connect(actions->previousFrame(), &QAction::triggered, mPlayback, &Playback::previousFrame);
    connect(actions->nextFrame(), &QAction::triggered, mPlayback, &Playback::nextFrame);
    connect(actions->previousKeyframe(), &QAction::triggered, mPlayback, &Playback::previousKeyframe);
    connect(actions->nextKeyframe(), &QAction::triggered, mPlayback, &Playback::nextKeyframe);
    connect(actions->insertKeyframe(), &QAction::triggered, mView,
            [this] { mView->insertKeyframe(mDocument->currentFrame()); });
    connect(actions->deleteKeyframes(), &QAction::triggered, mView, &TimelineView::deleteSelected);
    connect(actions->duplicateKeyframe(), &QAction::triggered, mView, &TimelineView::duplicateSelected);
    connect(actions->removeLastStroke(), &QAction::triggered, this, [this] {
        if (const QString refused = mDocument->removeLastStroke(); !refused.isEmpty())
            emit editRefused(refused);
    });
}

} // namespace linea
