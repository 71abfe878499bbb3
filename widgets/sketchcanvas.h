#pragma once
// The 3-D view: the shaded, GPU-skinned character on a grid, with an orbit camera, and the
// sketching of lines of action over it.

#include "canvas/onionskin.h"
#include "canvas/solveanimation.h"
#include "gl/antialiasing.h"
#include "gl/backdroprenderer.h"
#include "gl/imagerenderer.h"
#include "gl/meshrenderer.h"
#include "gl/overlayrenderer.h"
#include "orbitcamera.h"
#include "solve/bodylinechoice.h"

#include <QElapsedTimer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>
#include <QPointer>
#include <QTimer>

#include <optional>

class QTabletEvent;

namespace linea {

class Document;
class SketchTool;

/** Milliseconds of one canvas frame, whole and by pass (measured with glFinish between passes). */
/** What a frame measures: nothing, its whole GL time, or each pass too (a glFinish between passes). */
enum class FrameTiming { Off, Total, Passes };

struct FrameTimes {
    double total = 0, scene = 0, backdrop = 0, antialias = 0, overlay = 0;
};

/**
 * Draws the document's character in its current pose. Right drag or Alt + left drag orbits,
 * middle drag pans, the wheel zooms towards the cursor; left drag (mouse or tablet) draws a line
 * of action (Shift or the tool's secondary mode: a secondary line) on the tool's body line,
 * solved on release through the document's undo stack, then shown converging. Its camera
 * projects exactly like core's projectToPixels over viewport().
 */
class SketchCanvas : public QOpenGLWidget, protected QOpenGLExtraFunctions
{
    Q_OBJECT

public:
    explicit SketchCanvas(Document *document, QWidget *parent = nullptr);
    Document *document() const { return mDocument; }
    ~SketchCanvas() override;

    Camera camera() const { return mOrbit.camera(); }
    /** The widget's size in logical pixels, the space of strokes and projectToPixels. */
    Viewport viewport() const;
    const OrbitCamera &orbitCamera() const { return mOrbit; }
    void setOrbitCamera(const OrbitCamera &orbit, bool animate = false);
    const std::vector<Vec2> &strokePoints() const { return mStroke; }
    /** Widths (pixels) of the stroke being drawn, from the tablet's pressure (fixed for a mouse). */
    const std::vector<double> &strokeWidths() const { return mStrokeWidths; }

    /** The tool whose body line, secondary mode and hovered line strokes use (may be null). */
    void setSketchTool(SketchTool *tool);

    bool showsLineOfAction() const { return mShowLineOfAction; }
    bool showsStrokeHistory() const { return mShowHistory; }
    const OnionSkinSettings &onionSkin() const { return mOnion; }
    /** The AA the canvas chose for this GL (known after the first frame). */
    AaMode antialiasing() const { return mAaMode; }
    /** Poses shown by the last stroke's converging animation (0 before any stroke). */
    int solveAnimationFrames() const { return mAnimation.frameCount(); }
    /** Live previews solved while drawing the current / last stroke. */
    int previewCount() const { return mPreviewCount; }

    /**
     * True when the next frame is antialiased. With FXAA (software GL) frames drawn while the
     * view moves skip it and a still frame follows 150 ms later; MSAA is always on.
     */
    bool antialiasesNextFrame() const;

    /** Reports GPU-complete paint times (adds glFinish calls a frame); for benchmarks. */
    void setFrameTiming(FrameTiming timing) { mFrameTiming = timing; }
    double lastFrameMs() const { return mTimes.total; }
    const FrameTimes &lastFrameTimes() const { return mTimes; }
    /** Frames drawn so far: a caller of repaint() can tell whether it painted. */
    long paintedFrames() const { return mPaintedFrames; }

public slots:
    void setViewPreset(linea::ViewPreset preset);
    void frameCharacter();
    void setShowLineOfAction(bool on);
    void setShowStrokeHistory(bool on);
    void setOnionSkinEnabled(bool on);
    void setOnionSkinFrames(int before, int after);
    void setOnionSkinOpacity(double opacity);
    /** Re-reads the onion/... QSettings keys (after the preferences dialog wrote them). */
    void reloadOnionSkinSettings();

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
    void tabletEvent(QTabletEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;

private:
    enum class Drag { None, Orbit, Pan, Stroke };

    void releaseGl();
    void onCharacterChanged();
    void onPoseChanged();
    void onProjectChanged();
    void uploadScene();
    void advanceTransition();
    void drawScene(GLuint target);
    void drawCharacterPasses(const RenderFrame &frame, bool multisampled);
    void updateGrid(); ///< rebuilds the floor grid when the camera or the viewport changed
    std::vector<QRect> characterTilesFb(const RenderFrame &frame) const; ///< where FXAA runs
    RenderFrame renderFrame() const;
    /** The camera framing the current pose, or every keyframe's pose too (a project just opened). */
    OrbitCamera framedCamera(const OrbitCamera &from, bool wholeSequence = false) const;
    void frameIfNeeded(); ///< frames a newly set character's whole sequence, once
    void moveCamera(const OrbitCamera &orbit);
    void markOverlayDirty();
    void markMotion() { mMotionClock.start(); }
    std::vector<OverlayVertex> overlayVertices() const;
    std::vector<Vec3> shownJoints() const;
    void updateReferenceImage();

    // sketchcanvasstroke.cpp: drawing strokes, the live preview and the converging animation.
    void beginStroke(const QPointF &at, double pressure);
    void extendStroke(const QPointF &at, double pressure);
    void finishStroke(bool secondaryModifier);
    Stroke strokeToSolve(bool secondaryModifier) const;
    std::string primaryLineFor(const Stroke &stroke) const;
    void runPreview();
    void tickAnimation();

    Document *mDocument;
    QPointer<SketchTool> mTool;
    OrbitCamera mOrbit;
    ViewTransition mTransition;
    QElapsedTimer mTransitionClock;
    QElapsedTimer mMotionClock; ///< since the view last moved: FXAA waits for a still frame
    QTimer mStillFrame;
    QTimer mTransitionTicks;
    BackdropRenderer mBackdrop;
    Camera mGridCamera;
    Viewport mGridViewport;
    double mGridUnit = 0;
    bool mGridValid = false;
    MeshRenderer mMesh;
    OverlayRenderer mOverlay;
    ImageRenderer mImage;
    FxaaPass mFxaa;
    MsaaTarget mMsaa;
    AaMode mAaMode = AaMode::None;
    bool mGlReady = false;
    bool mMeshDirty = true;
    bool mPoseDirty = true;
    bool mOverlayDirty = true;
    bool mImageDirty = true;
    bool mNeedsFraming = true;
    Drag mDrag = Drag::None;
    QPointF mLastMouse;
    bool mTabletDown = false;
    std::vector<Vec2> mStroke;
    std::vector<double> mStrokeWidths;
    std::vector<RigidTransform> mSkinning;     ///< the document's pose
    std::vector<RigidTransform> mShownSkinning; ///< what is drawn: animation, preview or mSkinning
    std::vector<Vec3> mRestJoints;

    // The pose converging after release, and the live preview while drawing.
    SolveAnimation mAnimation;
    QElapsedTimer mAnimationClock;
    QTimer mAnimationTicks;
    StrokeSolver mAnimationSolver;
    StrokeSolver mPreviewSolver;
    Pose mStrokeStart;
    std::optional<std::vector<RigidTransform>> mPreviewSkinning;
    QElapsedTimer mPreviewClock;
    double mLastPreviewMs = 0;
    qint64 mLastPreviewAt = -1;
    int mPreviewCount = 0;

    bool mShowLineOfAction = true;
    bool mShowHistory = false;
    OnionSkinSettings mOnion;
    std::vector<OnionGhost> mGhosts;
    QString mImagePath;
    float mImageOpacity = 0;
    QSizeF mImageSize;

    FrameTiming mFrameTiming = FrameTiming::Off;
    FrameTimes mTimes;
    long mPaintedFrames = 0;
};

} // namespace linea
