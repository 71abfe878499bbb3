// The main window's File menu, window title, autosave, layout persistence and drag and drop.
#include "mainwindow.h"

#include "actions.h"
#include "dialogs/preferencesdialog.h"
#include "document.h"
#include "export/exportrunner.h"
#include "files/autosave.h"
#include "files/filecontroller.h"
#include "files/recovery.h"
#include "settings.h"
#include "canvas/sketchcanvas.h"

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QMetaMethod>
#include <QMimeData>
#include <QStatusBar>
#include <QUndoStack>

namespace linea {

namespace {
const QStringList kCharacterSuffixes = {"bvh", "fbx", "gltf", "glb", "dae"};

/** The first local file of a drop that Linea can open, or "". */
QString droppedFile(const QMimeData *mime)
{
    if (!mime || !mime->hasUrls())
        return {};
    for (const QUrl &url : mime->urls()) {
        const QString suffix = QFileInfo(url.toLocalFile()).suffix().toLower();
        if (url.isLocalFile() && (suffix == QLatin1String("linea") || kCharacterSuffixes.contains(suffix)))
            return url.toLocalFile();
    }
    return {};
}
} // namespace

void MainWindow::setupFiles()
{
    mFiles = new FileController(mDocument, mSettings.get(), this);
    mAutosave = new Autosave(mDocument, defaultRecoveryDir(), this);
    mAutosave->setIntervalSeconds(mSettings->autosaveSeconds());
    setAcceptDrops(true);
    connect(mActions->newProject(), &QAction::triggered, mFiles, &FileController::newProject);
    connect(mActions->closeProject(), &QAction::triggered, mFiles, &FileController::closeProject);
    connect(mActions->openProject(), &QAction::triggered, mFiles, &FileController::open);
    connect(mActions->saveProject(), &QAction::triggered, mFiles, &FileController::save);
    connect(mActions->saveProjectAs(), &QAction::triggered, mFiles, &FileController::saveAs);
    // Every edit says what it did in the status bar; a save too (issue 28, item 9).
    connect(mFiles, &FileController::saved, this, [this] {
        statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(mDocument->filePath()).fileName()), 6000);
    });
    connect(mActions->exportAnimation(), &QAction::triggered, this,
            [this] {
                exportWithDialog(*mDocument, *mSettings, this,
                                 [this](const QString &message) { statusBar()->showMessage(message, 10000); });
            });
    connect(mActions->preferences(), &QAction::triggered, this, &MainWindow::showPreferences);
    connect(mDocument, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(mDocument->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    updateTitle();
}

void MainWindow::createFileMenu(QMenu *file)
{
    file->addAction(mActions->newProject());
    file->addAction(mActions->openProject());
    mRecentMenu = file->addMenu(tr("Open &Recent"));
    connect(mRecentMenu, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
    fillRecentMenu();
    file->addSeparator();
    file->addAction(mActions->saveProject());
    file->addAction(mActions->saveProjectAs());
    file->addAction(mActions->closeProject());
    file->addSeparator();
    file->addAction(mActions->exportAnimation());
    file->addSeparator();
    file->addAction(mActions->preferences());
    file->addSeparator();
}

void MainWindow::fillRecentMenu()
{
    mRecentMenu->clear();
    const QStringList recent = mSettings->recentFiles();
    for (int i = 0; i < recent.size(); ++i) {
        // &1 … &9 and &0 as accelerators, as desktop apps number their recent files.
        const QString text = tr("&%1 %2").arg((i + 1) % 10).arg(QDir::toNativeSeparators(recent[i]));
        QAction *action = mRecentMenu->addAction(text);
        connect(action, &QAction::triggered, this, [this, path = recent[i]] {
            if (!QFileInfo::exists(path))
                mSettings->removeRecentFile(path);
            mFiles->openFile(path);
        });
    }
    if (recent.isEmpty())
        mRecentMenu->addAction(tr("No Recent Files"))->setEnabled(false);
    mRecentMenu->addSeparator();
    QAction *clear = mRecentMenu->addAction(tr("&Clear Menu"));
    clear->setEnabled(!recent.isEmpty());
    connect(clear, &QAction::triggered, this, [this] { mSettings->clearRecentFiles(); });
}

void MainWindow::updateTitle()
{
    // [*] is where Qt shows "*" while the window is modified.
    setWindowTitle(tr("%1[*] — Linea").arg(mFiles->displayName()));
    setWindowModified(mFiles->isModified());
}

void MainWindow::showPreferences()
{
    PreferencesDialog dialog(mSettings.get(), this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    mAutosave->setIntervalSeconds(mSettings->autosaveSeconds());
    mCanvas->setOnionSkin(mSettings->onionSkin());
    mActions->onionSkin()->setChecked(mCanvas->onionSkin().enabled);
}

void MainWindow::restoreLayout()
{
    restoreGeometry(mSettings->windowGeometry());
    restoreState(mSettings->windowState());
}

bool MainWindow::offerRecovery(const QString &path)
{
    return linea::offerRecovery(*mFiles, defaultRecoveryDir(), {}, path);
}

void MainWindow::startPlayback()
{
    if (!mActions->playPause()->isChecked())
        mActions->playPause()->trigger();
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!mFiles->maybeSave()) {
        event->ignore();
        return;
    }
    mSettings->setWindowGeometry(saveGeometry());
    mSettings->setWindowState(saveState());
    mAutosave->finish(); // a clean exit leaves no recovery file
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (!droppedFile(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QString path = droppedFile(event->mimeData());
    if (path.isEmpty())
        return;
    event->acceptProposedAction();
    openDropped(path);
}

void MainWindow::openDropped(const QString &path)
{
    if (QFileInfo(path).suffix().toLower() == QLatin1String("linea")) {
        mFiles->openFile(path);
        return;
    }
    if (isSignalConnected(QMetaMethod::fromSignal(&MainWindow::characterFileDropped)))
        emit characterFileDropped(path);
    else
        mFiles->reportError(tr("Importing characters is not available in this build: %1").arg(path));
}

} // namespace linea
