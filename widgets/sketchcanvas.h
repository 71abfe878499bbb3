#pragma once
// The 3-D view: the shaded, GPU-skinned character on a grid, with an orbit camera.

#include "gl/backgroundrenderer.h"
#include "gl/groundrenderer.h"
#include "gl/meshrenderer.h"
#include "gl/strokerenderer.h"
#include "orbitcamera.h"

#include <QElapsedTimer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>
#include <QTimer>

namespace linea {

class Document;

/**
 * Draws the document's character in its current pose. Right drag or Alt + left drag orbits,
 * middle drag pans, the wheel zooms towards the cursor; left drag draws a line of action (Shift:
 * a secondary line), solved on release through the document's undo stack. Its camera projects exactly like core's projectToPixels over viewport().
 */
class SketchCanvas : public QOpenGLWidget, protected QOpenGLExtraFunctions
{
    Q_OBJECT

public:
    explicit SketchCanvas(Document *document, QWidget *parent = nullptr);
    ~SketchCanvas() override;

    Camera camera() const { return mOrbit.camera(); }
    /** The widget's size in logical pixels, the space of strokes and projectToPixels. */
    Viewport viewport() const;
    const OrbitCamera &orbitCamera() const { return mOrbit; }
    void setOrbitCamera(const OrbitCamera &orbit, bool animate = false);
    const std::vector<Vec2> &strokePoints() const { return mStroke; }

    /** Reports GPU-complete paint times (adds a glFinish a frame); for benchmarks. */
    void setFrameTiming(bool on) { mFrameTiming = on; }
    double lastFrameMs() const { return mLastFrameMs; }

public slots:
    void setViewPreset(linea::ViewPreset preset);
    void frameCharacter();

signals:
    void cameraChanged();
    /** A drawn stroke the solver refused, with its message (for the status bar). */
    void strokeRefused(const QString &message);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;

private:
    enum class Drag { None, Orbit, Pan, Stroke };

    void releaseGl();
    void onCharacterChanged();
    void onPoseChanged();
    void uploadScene();
    void advanceTransition();
    void drawScene();
    RenderFrame renderFrame() const;
    OrbitCamera framedCamera(const OrbitCamera &from) const;
    void moveCamera(const OrbitCamera &orbit);

    Document *mDocument;
    OrbitCamera mOrbit;
    ViewTransition mTransition;
    QElapsedTimer mTransitionClock;
    QTimer mTransitionTicks;
    BackgroundRenderer mBackground;
    MeshRenderer mMesh;
    GroundRenderer mGround;
    StrokeRenderer mStrokeRenderer;
    bool mGlReady = false;
    bool mMeshDirty = true;
    bool mPoseDirty = true;
    bool mStrokeDirty = false;
    bool mNeedsFraming = true;
    Drag mDrag = Drag::None;
    QPointF mLastMouse;
    std::vector<Vec2> mStroke;
    std::vector<RigidTransform> mSkinning;
    bool mFrameTiming = false;
    double mLastFrameMs = 0;
};

} // namespace linea
