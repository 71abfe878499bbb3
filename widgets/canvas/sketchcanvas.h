#pragma once
// The 3-D view: the shaded, GPU-skinned character on a grid, with an orbit camera, and the
// sketching of lines of action over it. This widget routes input and the document's signals;
// the camera, the stroke and the GL passes are its three parts (canvas/cameracontroller.h,
// canvas/strokecontroller.h, canvas/canvasrenderer.h).

#include "canvas/cameracontroller.h"
#include "canvas/frametimes.h"
#include "canvas/strokecontroller.h"
#include "gl/aamode.h"
#include "view/onionskin.h"

#include <QElapsedTimer>
#include <QImage>
#include <QPointer>
#include <QTimer>
#include <QWidget>

#include <memory>

class QTabletEvent;

namespace linea {

class CanvasRenderer;
class CanvasWindow;
class Document;
class SketchTool;

/**
 * Draws the document's character in its current pose. Right drag or Alt + left drag orbits,
 * middle drag pans, the wheel zooms towards the cursor; left drag (mouse or tablet) draws a line
 * of action (Shift or the tool's secondary mode: a secondary line) on the tool's body line,
 * solved on release through the document's undo stack, then shown converging. Ctrl + click on a
 * joint, or P over it, pins or unpins it on the current keyframe (a marker shows it). Its camera
 * projects exactly like core's projectToPixels over viewport().
 */
class SketchCanvas : public QWidget
{
    Q_OBJECT

public:
    explicit SketchCanvas(Document *document, QWidget *parent = nullptr);
    ~SketchCanvas() override;
    Document *document() const { return mDocument; }

    CameraController &cameraController() { return mCamera; }
    StrokeController &strokeController() { return mStroke; }
    Camera camera() const { return mCamera.camera(); }
    /** The widget's size in logical pixels, the space of strokes and projectToPixels. */
    Viewport viewport() const;
    const OrbitCamera &orbitCamera() const { return mCamera.orbit(); }
    void setOrbitCamera(const OrbitCamera &orbit, bool animate = false) { mCamera.setOrbit(orbit, animate); }
    const std::vector<Vec2> &strokePoints() const { return mStroke.points(); }
    const std::vector<double> &strokeWidths() const { return mStroke.widths(); }

    /** The tool whose body line, secondary mode and hovered line strokes use (may be null). */
    void setSketchTool(SketchTool *tool);

    bool showsLineOfAction() const { return mShowLineOfAction; }
    bool showsStrokeHistory() const { return mShowHistory; }
    const OnionSkinSettings &onionSkin() const { return mOnion; }
    /** The AA the canvas chose for this GL (known after the first frame). */
    AaMode antialiasing() const;
    int solveAnimationFrames() const { return mStroke.animationFrames(); }
    int previewCount() const { return mStroke.previewCount(); }
    /** The joint under the cursor, what Ctrl + click and P pin (-1: none within reach). */
    int hoveredJoint() const { return mHoveredJoint; }
    /** The joint drawn nearest `at` (widget pixels) within a pick radius, or -1. */
    int jointAt(QPointF at) const;

    /**
     * True when the next frame is antialiased. With FXAA (software GL) frames drawn while the
     * view moves skip it and a still frame follows 150 ms later; MSAA is always on.
     */
    bool antialiasesNextFrame() const;

    /** True once the GL surface is on screen (frames can be presented). */
    bool isExposed() const;
    /** Paints and presents a frame now (benchmarks and tests; the app paints on update()). */
    void paintNow();
    /** Renders a frame off screen, as the next frame would look, and reads it back. */
    QImage grabFramebuffer();

    /** Reports GPU-complete paint times (adds glFinish calls a frame); for benchmarks. */
    void setFrameTiming(FrameTiming timing);
    double lastFrameMs() const { return lastFrameTimes().total; }
    const FrameTimes &lastFrameTimes() const;
    /** Frames drawn so far: a caller of paintNow() can tell whether it painted. */
    long paintedFrames() const { return mPaintedFrames; }

public slots:
    void setViewPreset(linea::ViewPreset preset) { mCamera.setViewPreset(preset); }
    void frameCharacter() { mCamera.frameCharacter(); }
    void setFollowCharacter(bool on) { mCamera.setFollowCharacter(on); }
    void setShowLineOfAction(bool on);
    void setShowStrokeHistory(bool on);
    void setOnionSkin(const linea::OnionSkinSettings &settings);
    void setOnionSkinEnabled(bool on);
    void setOnionSkinFrames(int before, int after);
    void setOnionSkinOpacity(double opacity);
    /** Pins or unpins the joint under the mouse cursor (the P key); says why not when there is none. */
    void togglePinUnderCursor();

signals:
    void cameraChanged();
    /** A frame reached the screen (its buffers were swapped). */
    void framePresented();
    /** A drawn stroke the solver refused, or a pin, with its message (for the status bar). */
    void strokeRefused(const QString &message);
    /** What a canvas edit did (a pin set or taken off), for the status bar. */
    void statusMessage(const QString &message);

protected:
    void resizeEvent(QResizeEvent *event) override;
    void showEvent(QShowEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void tabletEvent(QTabletEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void leaveEvent(QEvent *event) override;

private:
    enum class Drag { None, Orbit, Pan, Stroke };

    void initializeGl();
    void paintGl();
    void releaseGl();
    /** Brings the renderer's inputs up to date and draws into target. */
    void drawFrame(unsigned target);
    void requestFrame();
    void takeFocus();
    void markMotion();
    void markOverlayDirty();
    void onCharacterChanged();
    void onPoseChanged();
    void onProjectChanged();
    std::vector<Vec3> shownJoints(const std::vector<RigidTransform> &skinning) const;
    void rebuildOverlay(std::span<const Vec3> joints, std::span<const RigidTransform> skinning);
    /** The skinning on screen: the stroke's preview or animation, else the document's pose. */
    const std::vector<RigidTransform> &shownSkinning() const;

    // sketchcanvaspins.cpp: pinning the joint under the cursor.
    void hoverJoint(QPointF at);
    void togglePinAt(QPointF at);

    Document *mDocument;
    QPointer<SketchTool> mTool;
    CameraController mCamera;
    StrokeController mStroke;
    CanvasWindow *mWindow;
    std::unique_ptr<CanvasRenderer> mRenderer;

    QElapsedTimer mMotionClock; ///< since the view or the pose last moved: FXAA waits for a still frame
    QTimer mStillFrame;
    Drag mDrag = Drag::None;
    QPointF mLastMouse;
    bool mTabletDown = false;
    bool mPoseDirty = true, mOverlayDirty = true;
    std::vector<RigidTransform> mSkinning; ///< the document's pose
    std::vector<Vec3> mRestJoints;
    int mHoveredJoint = -1;

    bool mShowLineOfAction = true;
    bool mShowHistory = false;
    OnionSkinSettings mOnion;
    long mPaintedFrames = 0;
};

} // namespace linea
