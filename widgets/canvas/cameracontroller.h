#pragma once
// The canvas's camera: turning, panning and zooming from input, eased moves to view presets and
// framings, the automatic framing of a newly set character, and following the character's root
// through playback and scrubbing, and going back to the project's shot camera. No GL, no widget: the canvas routes input here and redraws on
// changed().

#include "view/orbitcamera.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <optional>

namespace linea {

class Document;

class CameraController : public QObject
{
    Q_OBJECT

public:
    explicit CameraController(const Document *document, QObject *parent = nullptr);

    const OrbitCamera &orbit() const { return mOrbit; }
    Camera camera() const { return mOrbit.camera(); }
    /** Where a glide ends, or the camera when it is not gliding. */
    const OrbitCamera &destination() const
    {
        return mTransition.isActive() ? mTransition.destination() : mOrbit;
    }
    bool isGliding() const { return mTransition.isActive(); }

    /** The view's size in logical pixels: framing fits it, panning and zooming follow it. */
    void setViewport(const Viewport &viewport) { mViewport = viewport; }
    const Viewport &viewport() const { return mViewport; }

    /** Moves there now, or glides there; an explicit view replaces the pending first framing. */
    void setOrbit(const OrbitCamera &orbit, bool animate = false);

    // Input. Each stops a glide.
    /** How far above the floor a turn keeps the eye, as a fraction of its distance to the target. */
    static constexpr double kEyeAboveFloor = 0.02;
    /** A drag by pixels turns the view (right drag turns the scene right), the eye kept above the floor. */
    void turn(double dxPixels, double dyPixels);
    /** A drag by pixels moves the view so the point under the cursor follows it. */
    void pan(const Vec2 &deltaPixels);
    /** Wheel steps at a pixel (> 0 moves in), keeping the point under it fixed. */
    void zoom(const Vec2 &pixel, double steps);
    void stop() { mTransition.stop(); }

    void setViewPreset(ViewPreset preset);
    /**
     * Moves (or glides) the view to the project's shot camera (Project::shotCamera); false when
     * it has none. A view move, never a document edit.
     */
    bool toShotCamera(bool animate = true);
    /** Frames the current pose; pressed again with the view unchanged, the whole sequence. */
    void frameCharacter();
    /**
     * A new character (or project) will be framed, its whole sequence in view: now when the
     * viewport is final (`now`), else on the next advance().
     */
    void requestFraming(bool now);
    /**
     * World space changed units by `mapping` (the same character again): the view, a
     * glide's end and the pose's framing move with it, so the screen shows what it showed.
     */
    void mapWorld(const WorldMapping &mapping);

    /**
     * Follow Character (a view setting, off by default): while on, each change of the current
     * frame (playing, scrubbing) moves the view by as much as the character's root moved, so it
     * stays where it is on screen. Edits of the pose at the same frame (a stroke) move nothing.
     */
    void setFollowCharacter(bool on);
    bool followsCharacter() const { return mFollow; }

    /** Brings a glide up to date and does a pending framing; the canvas calls it before each frame. */
    void advance();

signals:
    /** The camera moved: input, a step of a glide or a framing. */
    void changed();

private:
    /** The camera framing the current pose, or every keyframe's pose too (a project just opened). */
    OrbitCamera framed(const OrbitCamera &from, bool wholeSequence = false) const;
    void moveTo(const OrbitCamera &orbit);
    /** The point Follow Character tracks: the root joint in the document's pose. */
    std::optional<Vec3> anchor() const;
    /** After a frame change: shifts the view (and a glide's ends) by the anchor's move. */
    void followAnchor();

    const Document *mDocument;
    OrbitCamera mOrbit;
    Viewport mViewport{640, 480};
    ViewTransition mTransition;
    QElapsedTimer mTransitionClock;
    QTimer mTransitionTicks;
    bool mNeedsFraming = true;
    static constexpr double kGlideMs = 280;
    double mGlideMs = kGlideMs; ///< the running glide's length (Follow restarts it with what is left)
    bool mFollow = false;
    bool mFrameChanged = false;    ///< the next pose change comes from a new current frame
    std::optional<Vec3> mAnchor;   ///< where the root was when the view last followed it
    std::optional<OrbitCamera> mPoseFraming; ///< the last frameCharacter()'s view of the pose, if it was one
};

} // namespace linea
