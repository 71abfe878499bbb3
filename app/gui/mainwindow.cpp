#include "mainwindow.h"

#include "actions.h"
#include "document.h"
#include "sketchcanvas.h"

#include <QAction>
#include <QApplication>
#include <QMenuBar>

namespace linea {

MainWindow::MainWindow(Document *document, QWidget *parent)
    : QMainWindow(parent), mDocument(document), mActions(new Actions(this)),
      mCanvas(new SketchCanvas(document, this))
{
    setWindowTitle(tr("Linea"));
    setCentralWidget(mCanvas);
    createMenus();
    connect(mActions->quit(), &QAction::triggered, qApp, &QApplication::quit);
    connect(mActions->frameCharacter(), &QAction::triggered, mCanvas, &SketchCanvas::frameCharacter);
    for (const auto &[preset, action] : mActions->viewPresets())
        connect(action, &QAction::triggered, mCanvas,
                [this, preset = preset] { mCanvas->setViewPreset(preset); });
    resize(1400, 900);
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(mActions->quit());
    QMenu *view = menuBar()->addMenu(tr("&View"));
    for (const auto &entry : mActions->viewPresets())
        view->addAction(entry.second);
    view->addSeparator();
    view->addAction(mActions->frameCharacter());
}

} // namespace linea
