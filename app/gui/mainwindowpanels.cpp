// The main window's sketching wiring: the sketch tool shared by the canvas and the body-line
// panel, the main toolbar, File > Import Character and Edit > Floor Limits the Pose.
#include "mainwindow.h"

#include "actions.h"
#include "dialogs/importcharacterdialog.h"
#include "dialogs/importprogress.h"
#include "document.h"
#include "panels/bodylinepanel.h"
#include "settings.h"
#include "canvas/sketchcanvas.h"
#include "canvas/sketchtool.h"

#include <QAction>
#include <QMenu>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>

namespace linea {

void MainWindow::setupSketching()
{
    mTool = new SketchTool(this);
    mCanvas->setSketchTool(mTool);
    mBodyLinePanel = new BodyLinePanel(mDocument, mTool, this);
    addDockWidget(Qt::LeftDockWidgetArea, mBodyLinePanel);
    // Every dock belongs in View, so a closed one can be opened again (issue 28, item 5).
    if (mViewMenu)
        mViewMenu->addAction(mBodyLinePanel->toggleViewAction());

    QToolBar *toolbar = addToolBar(tr("Main Toolbar"));
    toolbar->setObjectName(QStringLiteral("mainToolBar")); // for the saved dock layout
    toolbar->addAction(mActions->secondaryLine());
    toolbar->addSeparator();
    for (const auto &entry : mActions->viewPresets())
        toolbar->addAction(entry.second);
    toolbar->addAction(mActions->shotCamera());
    toolbar->addAction(mActions->frameCharacter());

    connect(mActions->secondaryLine(), &QAction::toggled, mTool, &SketchTool::setSecondary);
    connect(mTool, &SketchTool::secondaryChanged, mActions->secondaryLine(), &QAction::setChecked);
    connect(mActions->importCharacter(), &QAction::triggered, this, &MainWindow::chooseCharacterFile);
    // The floor option is the project's: the action edits it (undoable) and shows it.
    const auto showFloor = [this] { mActions->floorLimit()->setChecked(mDocument->project().floor); };
    connect(mActions->floorLimit(), &QAction::triggered, this, [this, showFloor](bool on) {
        if (const QString refused = mDocument->setFloorLimit(on); !refused.isEmpty())
            statusBar()->showMessage(refused, 6000);
        else
            statusBar()->showMessage(on ? tr("The floor limits the pose: no stroke takes a joint under it")
                                        : tr("The floor no longer limits the pose"),
                                     6000);
        showFloor(); // a refused edit leaves the check mark as the project is
    });
    connect(mDocument, &Document::floorChanged, this, showFloor);
    connect(mDocument, &Document::projectReset, this, showFloor);
    showFloor();
    connect(this, &MainWindow::characterFileDropped, this, &MainWindow::importCharacterFile);
}

void MainWindow::chooseCharacterFile()
{
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import Character"), mSettings->lastFolder(QStringLiteral("character")),
        tr("Characters (*.bvh *.fbx *.gltf *.glb *.dae *.x);;All files (*)"));
    if (path.isEmpty())
        return;
    mSettings->setLastFolder(QStringLiteral("character"), QFileInfo(path).absolutePath());
    importCharacterFile(path);
}

void MainWindow::importCharacterFile(const QString &path)
{
    std::optional<Expected<Character>> imported = importCharacterWithProgress(this, path);
    if (!imported)
        return; // cancelled: the user asked for nothing
    ImportCharacterDialog dialog(path, std::move(*imported), this); // a file that does not load is explained there
    if (dialog.exec() != QDialog::Accepted)
        return;
    QApplication::setOverrideCursor(Qt::WaitCursor); // every keyframe is solved again (another rig)
    const QString error = mDocument->changeCharacter(dialog.takeCharacter(), dialog.humanoidOverride());
    QApplication::restoreOverrideCursor();
    if (!error.isEmpty()) {
        QMessageBox::warning(this, tr("Import Character"),
                             tr("The strokes of this project do not pose that character, so it was not "
                                "imported:\n%1")
                                 .arg(error));
        return;
    }
    if (!mDocument->characterMapping()) // the same skeleton again keeps the view on its strokes
        mCanvas->frameCharacter();
}

} // namespace linea
