// The main window's Help menu: Keyboard Shortcuts (built from Actions), the documentation, About.
#include "mainwindow.h"

#include "actions.h"
#include "dialogs/shortcutsdialog.h"

#include <QAction>
#include <QApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QUrl>

namespace linea {

namespace {

/** README.md of an installed Linea (share/doc/linea) or of the source tree it was built from. */
QString documentationFile()
{
    const QString installed =
        QDir(QCoreApplication::applicationDirPath()).filePath("../share/doc/linea/README.md");
    for (const QString &candidate : {installed, QStringLiteral(LINEA_DOC_DIR "/README.md")})
        if (QFileInfo(candidate).isFile())
            return QFileInfo(candidate).canonicalFilePath();
    return {};
}

} // namespace

void MainWindow::createHelpMenu()
{
    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(mActions->keyboardShortcuts());
    help->addAction(mActions->documentation());
    help->addSeparator();
    help->addAction(mActions->about());
    help->addAction(mActions->aboutQt());
    connect(mActions->keyboardShortcuts(), &QAction::triggered, this, &MainWindow::showShortcuts);
    connect(mActions->documentation(), &QAction::triggered, this, &MainWindow::openDocumentation);
    connect(mActions->about(), &QAction::triggered, this, &MainWindow::showAbout);
    connect(mActions->aboutQt(), &QAction::triggered, qApp, &QApplication::aboutQt);
    if (!mOpenUrl)
        mOpenUrl = [](const QUrl &url) { return QDesktopServices::openUrl(url); };
}

void MainWindow::showShortcuts()
{
    ShortcutsDialog dialog(mActions->all(), this);
    dialog.exec();
}

void MainWindow::openDocumentation()
{
    const QString file = documentationFile();
    if (file.isEmpty()) {
        QMessageBox::information(this, tr("Linea Documentation"),
                                 tr("The documentation is not installed with this copy of Linea: it is "
                                    "README.md and the docs folder of Linea's source."));
        return;
    }
    if (!mOpenUrl(QUrl::fromLocalFile(file)))
        QMessageBox::information(this, tr("Linea Documentation"),
                                 tr("No program could open the documentation. It is here:\n%1")
                                     .arg(QDir::toNativeSeparators(file)));
}

void MainWindow::showAbout()
{
    QMessageBox box(QMessageBox::NoIcon, tr("About Linea"),
                    tr("<h3>Linea %1</h3>"
                       "<p>Pose a 3D character by sketching lines of action: one stroke sets the whole "
                       "body, the camera turns to edit depth, keyframes play back and export to BVH, FBX "
                       "and glTF.</p>"
                       "<p>After <i>The Line of Action: an Intuitive Interface for Expressive Character "
                       "Posing</i>, M. Guay, M.-P. Cani and R. Ronfard, SIGGRAPH Asia 2013.</p>"
                       "<p>Built with Qt %2, Eigen and Assimp.</p>")
                        .arg(QCoreApplication::applicationVersion().isEmpty()
                                 ? QStringLiteral(LINEA_APP_VERSION)
                                 : QCoreApplication::applicationVersion(),
                             QString::fromLatin1(qVersion())),
                    QMessageBox::Close, this);
    box.setTextFormat(Qt::RichText);
    box.exec();
}

} // namespace linea
