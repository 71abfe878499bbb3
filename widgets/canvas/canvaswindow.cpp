#include "canvas/canvaswindow.h"

#include <QCoreApplication>
#include <QWidget>

namespace linea {

CanvasWindow::CanvasWindow(QWidget *input) : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate), mInput(input)
{
    // Keyboard focus stays with the canvas widget, so the main window's shortcuts keep working.
    setFlag(Qt::WindowDoesNotAcceptFocus);
}

void CanvasWindow::paintNow()
{
    if (!handle())
        return;
    update();
    QEvent request(QEvent::UpdateRequest);
    QCoreApplication::sendEvent(this, &request);
}

void CanvasWindow::initializeGL()
{
    if (onInitialize)
        onInitialize();
}

void CanvasWindow::paintGL()
{
    if (onPaint)
        onPaint();
}

bool CanvasWindow::event(QEvent *event)
{
    switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::Leave: // the canvas forgets the joint under the cursor
    case QEvent::TabletPress:
    case QEvent::TabletMove:
    case QEvent::TabletRelease:
    case QEvent::DragEnter:
    case QEvent::DragMove:
    case QEvent::DragLeave:
    case QEvent::Drop:
        // Positions are the same in both: the window fills the canvas widget.
        QCoreApplication::sendEvent(mInput, event);
        return event->isAccepted();
    default:
        return QOpenGLWindow::event(event);
    }
}

} // namespace linea
