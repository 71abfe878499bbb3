// MainWindow's timeline dock, Undo History dock, and the keyframe and playback menus.
#include "mainwindow.h"

#include "actions.h"
#include "document.h"
#include "timeline/timelinepanel.h"

#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QUndoView>

namespace linea {

void MainWindow::createTimeline(QMenu *edit, QMenu *view)
{
    mTimeline = new TimelinePanel(mDocument, this);
    mTimeline->bindActions(mActions);
    auto *timelineDock = new QDockWidget(tr("Timeline"), this);
    timelineDock->setObjectName(QStringLiteral("timelineDock")); // saveState() names docks by object name
    timelineDock->setWidget(mTimeline);
    addDockWidget(Qt::BottomDockWidgetArea, timelineDock);

    auto *historyDock = new QDockWidget(tr("Undo History"), this);
    historyDock->setObjectName(QStringLiteral("undoHistoryDock"));
    auto *history = new QUndoView(mDocument->undoStack(), historyDock);
    history->setEmptyLabel(tr("<empty>"));
    historyDock->setWidget(history);
    addDockWidget(Qt::RightDockWidgetArea, historyDock);
    historyDock->hide();

    edit->addSeparator();
    for (QAction *action : {mActions->removeLastStroke(), mActions->insertKeyframe(), mActions->deleteKeyframes(),
                            mActions->duplicateKeyframe()})
        edit->addAction(action);
    QMenu *playback = menuBar()->addMenu(tr("&Playback"));
    const std::vector<QAction *> actions = mActions->playbackActions();
    for (size_t i = 0; i < actions.size(); ++i) {
        if (i == 2 || i == 4 || i == 6) // play and loop | ends | frames | keyframes
            playback->addSeparator();
        playback->addAction(actions[i]);
    }
    playback->addSeparator();
    playback->addAction(mActions->playFromShotCamera());
    view->addSeparator();
    view->addAction(timelineDock->toggleViewAction());
    view->addAction(historyDock->toggleViewAction());
    connect(mTimeline, &TimelinePanel::editRefused, statusBar(),
            [this](const QString &message) { statusBar()->showMessage(message, 6000); });
}

} // namespace linea
