#include "mainwindow.h"

#include "actions.h"
#include "canvas/canvasactions.h"
#include "canvas/shotcameraactions.h"
#include "document.h"
#include "keyboardfocus.h"
#include "poseedits.h"
#include "settings.h"
#include "canvas/sketchcanvas.h"

#include <QAction>
#include <QApplication>
#include <QMenuBar>
#include <QStatusBar>
#include <QUndoStack>

namespace linea {

MainWindow::MainWindow(Document *document, QWidget *parent)
    : QMainWindow(parent), mDocument(document), mActions(new Actions(this)),
      mCanvas(new SketchCanvas(document, this)), mSettings(std::make_unique<Settings>())
{
    setCentralWidget(mCanvas);
    mCanvas->setOnionSkin(mSettings->onionSkin());
    setupFiles();
    createMenus();
    setupSketching();
    // close(), not quit(): the window asks about unsaved changes first.
    connect(mActions->quit(), &QAction::triggered, this, &QWidget::close);
    connect(mActions->frameCharacter(), &QAction::triggered, mCanvas, &SketchCanvas::frameCharacter);
    // Follow Character is a view setting: kept in Settings, not in the project, no undo step.
    mActions->followCharacter()->setChecked(mSettings->followCharacter());
    mCanvas->setFollowCharacter(mSettings->followCharacter());
    connect(mActions->followCharacter(), &QAction::toggled, this, [this](bool on) {
        mCanvas->setFollowCharacter(on);
        mSettings->setFollowCharacter(on);
    });
    connect(mActions->pinJoint(), &QAction::triggered, mCanvas, &SketchCanvas::togglePinUnderCursor);
    for (const auto &[preset, action] : mActions->viewPresets())
        connect(action, &QAction::triggered, mCanvas,
                [this, preset = preset] { mCanvas->setViewPreset(preset); });
    connect(mCanvas, &SketchCanvas::strokeRefused, statusBar(),
            [this](const QString &message) { statusBar()->showMessage(message, 6000);
    connect(mCanvas, &SketchCanvas::statusMessage, statusBar(),
            [this](const QString &message) { statusBar()->showMessage(message, 6000); }); });
    new KeyboardFocus(this, mCanvas); // fields and dialogs give the keys back to the canvas
    resize(1400, 900);
}

MainWindow::~MainWindow() = default;

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    createFileMenu(file);
    file->addAction(mActions->importCharacter());
    file->addSeparator();
    file->addAction(mActions->quit());
    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    // Parented to Actions, so Help > Keyboard Shortcuts lists them with the others.
    QAction *undo = mDocument->undoStack()->createUndoAction(mActions, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction *redo = mDocument->undoStack()->createRedoAction(mActions, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    createPoseMenu(edit);
    QMenu *view = menuBar()->addMenu(tr("&View"));
    mViewMenu = view;
    for (const auto &entry : mActions->viewPresets())
        view->addAction(entry.second);
    view->addSeparator();
    for (QAction *action : {mActions->shotCamera(), mActions->setShotCamera(), mActions->clearShotCamera(),
                            mActions->playFromShotCamera()})
        view->addAction(action);
    view->addSeparator();
    view->addAction(mActions->frameCharacter());
    view->addAction(mActions->followCharacter());
    view->addSeparator();
    for (QAction *action : {mActions->showLineOfAction(), mActions->showStrokeHistory(), mActions->onionSkin()})
        view->addAction(action);
    view->addSeparator();
    for (QAction *action : {mActions->loadReferenceImage(), mActions->loadFrameReferenceImage(),
                            mActions->referenceImageOpacity(), mActions->removeReferenceImage()})
        view->addAction(action);
    connectCanvasActions(*mActions, mCanvas, mDocument, this);
    mShotCamera = new ShotCameraActions(*mActions, mCanvas, mDocument, mSettings.get(), this);
    connect(mShotCamera, &ShotCameraActions::message, statusBar(),
            [this](const QString &message) { statusBar()->showMessage(message, 6000); });
    connect(mShotCamera, &ShotCameraActions::messageWithdrawn, statusBar(), [this](const QString &message) {
        if (statusBar()->currentMessage() == message)
            statusBar()->clearMessage();
    });
    createTimeline(edit, view);
    edit->addSeparator(); // grounding: pins on the current key, the floor as a limit of the solve
    edit->addAction(mActions->pinJoint());
    edit->addAction(mActions->floorLimit());
    createHelpMenu();
}

void MainWindow::createPoseMenu(QMenu *edit)
{
    mPoseEdits = new PoseEdits(mDocument, mActions, this);
    connect(mPoseEdits, &PoseEdits::message, statusBar(),
            [this](const QString &message) { statusBar()->showMessage(message, 6000); });
    edit->addSeparator();
    for (QAction *action : {mActions->copyPose(), mActions->pastePose(), mActions->pasteMirroredPose(),
                            mActions->mirrorPose()})
        edit->addAction(action);
    edit->addSeparator();
    edit->addAction(mActions->insertBreakdown());
    for (QAction *action : mActions->breakdownPresets())
        edit->addAction(action);
    edit->addAction(mActions->markBreakdown());
}

} // namespace linea
