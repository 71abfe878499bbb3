#pragma once
// The canvas's GL surface: a QOpenGLWindow shown inside the canvas widget through a window
// container. Unlike QOpenGLWidget, whose frames Qt composites into the top-level window through
// another full-window GL pass (~20 ms a frame at 1600x1000 on llvmpipe), it presents its frames
// itself. It draws through the canvas's callbacks and hands every input event to the canvas.

#include <QOpenGLWindow>

#include <functional>

class QWidget;

namespace linea {

class CanvasWindow : public QOpenGLWindow
{
    Q_OBJECT

public:
    /** Input events go to `input` (the canvas widget) as if they had happened there. */
    explicit CanvasWindow(QWidget *input);

    std::function<void()> onInitialize; ///< the context is current and new
    std::function<void()> onPaint;      ///< draw into defaultFramebufferObject()

    /** Paints a frame now, if the window can be painted (a synchronous update()). */
    void paintNow();

protected:
    void initializeGL() override;
    void paintGL() override;
    bool event(QEvent *event) override;

private:
    QWidget *mInput;
};

} // namespace linea
