#pragma once
// The stroke being drawn on the canvas: its points and pressure widths, the live preview solved
// while drawing, the solve through the document on release and the pose converging afterwards.
// No GL and no widget: the canvas feeds it pointer positions and draws what shownSkinning() gives.

#include "canvas/solveanimation.h"
#include "solve/bodylinechoice.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <optional>
#include <vector>

namespace linea {

class Document;
class SketchTool;

class StrokeController : public QObject
{
    Q_OBJECT

public:
    explicit StrokeController(Document *document, QObject *parent = nullptr);

    /** The tool whose body line and secondary mode strokes use (may be null: "auto", primary). */
    void setSketchTool(SketchTool *tool);

    /**
     * Starts a stroke at a pixel of the view it is drawn in. pressure is 0..1 from a tablet, or
     * negative for a mouse (a fixed width).
     */
    void begin(const Vec2 &at, double pressure, const Camera &camera, const Viewport &viewport);
    /** Adds a point; solves a live preview when there is time for one. */
    void extend(const Vec2 &at, double pressure);
    /**
     * Ends the stroke: solved through the document as one undo step (Shift or the tool's mode: a
     * secondary line), then the converging animation plays. A refused stroke emits refused().
     */
    void finish(bool secondaryModifier);
    /** Forgets the converging animation (the character it was recorded for is gone). */
    void clearAnimation();

    bool isDrawing() const { return mDrawing; }
    const std::vector<Vec2> &points() const { return mPoints; }
    /** Widths (pixels) of the stroke's points, from the tablet's pressure (fixed for a mouse). */
    const std::vector<double> &widths() const { return mWidths; }
    /** What the canvas shows instead of the document's pose: the preview or the animation; else null. */
    const std::vector<RigidTransform> *shownSkinning() const;

    /** Poses shown by the last stroke's converging animation (0 before any stroke). */
    int animationFrames() const { return mAnimation.frameCount(); }
    /** Live previews solved while drawing the current / last stroke. */
    int previewCount() const { return mPreviewCount; }
    /** The canvas's last frame time: a preview is skipped when it would drop the canvas below 30 fps. */
    void setFrameCost(double ms) { mFrameCostMs = ms; }

signals:
    /** The stroke's points changed (the overlay shows them). */
    void strokeChanged();
    /** The pose shown changed: a new preview, a step of the animation, or back to the document's. */
    void shownPoseChanged();
    /** A stroke the solver refused, with its message (for the status bar). */
    void refused(const QString &message);

private:
    Stroke strokeToSolve(bool secondaryModifier) const;
    std::string primaryLineFor(const Stroke &stroke) const;
    void runPreview();
    void tickAnimation();
    void clearStroke();

    Document *mDocument;
    QPointer<SketchTool> mTool;
    bool mDrawing = false;
    std::vector<Vec2> mPoints;
    std::vector<double> mWidths;
    Camera mCamera;
    Viewport mViewport;
    Pose mStart; ///< the document's pose when the stroke began

    StrokeSolver mPreviewSolver;
    std::optional<std::vector<RigidTransform>> mPreview;
    QElapsedTimer mPreviewClock;
    double mLastPreviewMs = 0;
    qint64 mLastPreviewAt = -1;
    int mPreviewCount = 0;
    double mFrameCostMs = 0;

    StrokeSolver mAnimationSolver;
    SolveAnimation mAnimation;
    QElapsedTimer mAnimationClock;
    QTimer mAnimationTicks;
};

} // namespace linea
