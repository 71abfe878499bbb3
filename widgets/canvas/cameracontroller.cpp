#include "canvas/cameracontroller.h"

#include "document.h"
#include "view/scenegeometry.h"

#include "skeleton/skeleton.h"

#include <algorithm>
#include <cmath>

namespace linea {

CameraController::CameraController(const Document *document, QObject *parent)
    : QObject(parent), mDocument(document)
{
    mOrbit.setPreset(ViewPreset::ThreeQuarter);
    mTransitionTicks.setInterval(15);
    connect(&mTransitionTicks, &QTimer::timeout, this, &CameraController::advance);
    // The document says the frame changed, then that the pose did: only that pose change moves
    // the view; any other (a stroke, an undo, a new character) re-anchors it where it is.
    // A new character or project starts from its own framing, not from the old root's place.
    connect(document, &Document::characterChanged, this, [this] { mAnchor.reset(); });
    connect(document, &Document::currentFrameChanged, this, [this] { mFrameChanged = true; });
    connect(document, &Document::poseChanged, this, [this] {
        if (mFollow && mFrameChanged)
            followAnchor();
        mFrameChanged = false;
        mAnchor = anchor();
    });
}

void CameraController::setFollowCharacter(bool on)
{
    mFollow = on;
    mAnchor = anchor();
}

std::optional<Vec3> CameraController::anchor() const
{
    const Character *character = mDocument->character();
    if (!character || character->skeleton.size() == 0)
        return std::nullopt;
    return worldPositions(character->skeleton, mDocument->pose())[0];
}

void CameraController::followAnchor()
{
    const std::optional<Vec3> now = anchor();
    if (!now || !mAnchor || mNeedsFraming)
        return;
    const Vec3 moved = *now - *mAnchor;
    if (moved.isZero())
        return;
    OrbitCamera orbit = mOrbit;
    orbit.target += moved;
    if (mTransition.isActive()) { // a glide ends on time, at a destination moved as much
        OrbitCamera to = mTransition.destination();
        to.target += moved;
        mGlideMs = std::max(1.0, mGlideMs - static_cast<double>(mTransitionClock.elapsed()));
        mTransition.start(orbit, to, mGlideMs);
        mTransitionClock.start();
    }
    moveTo(orbit);
}

void CameraController::setOrbit(const OrbitCamera &orbit, bool animate)
{
    mNeedsFraming = false; // an explicit view wins over the automatic first framing
    if (animate) {
        mGlideMs = kGlideMs;
        mTransition.start(mOrbit, orbit, mGlideMs);
        mTransitionClock.start();
        mTransitionTicks.start();
        emit changed();
        return;
    }
    mTransition.stop();
    moveTo(orbit);
}

void CameraController::moveTo(const OrbitCamera &orbit)
{
    mOrbit = orbit;
    emit changed();
}

void CameraController::turn(double dxPixels, double dyPixels)
{
    mTransition.stop();
    OrbitCamera orbit = mOrbit;
    orbit.orbit(dxPixels, dyPixels);
    // A turn stops with the eye above the floor (y = 0): below it the grid vanishes and the
    // character is seen from under the ground. A view already below (a pan) is left as it is.
    const double lowest = kEyeAboveFloor * orbit.distance;
    if (mOrbit.eye().y() >= lowest && orbit.eye().y() < lowest && orbit.distance > 0) {
        const double s = std::clamp((lowest - orbit.target.y()) / orbit.distance, -1.0, 1.0);
        orbit.pitchDeg = std::max(orbit.pitchDeg, std::asin(s) * 180.0 / 3.14159265358979323846);
    }
    moveTo(orbit);
}

void CameraController::pan(const Vec2 &deltaPixels)
{
    mTransition.stop();
    OrbitCamera orbit = mOrbit;
    orbit.pan(deltaPixels, mViewport);
    moveTo(orbit);
}

void CameraController::zoom(const Vec2 &pixel, double steps)
{
    mTransition.stop();
    OrbitCamera orbit = mOrbit;
    orbit.zoomTowards(pixel, steps, mViewport);
    moveTo(orbit);
}

void CameraController::setViewPreset(ViewPreset preset)
{
    OrbitCamera to = destination();
    to.setPreset(preset);
    setOrbit(framed(to), true);
}

bool CameraController::toShotCamera(bool animate)
{
    const std::optional<ShotCamera> &shot = mDocument->project().shotCamera;
    if (!shot)
        return false;
    setOrbit(orbitFromCamera(shot->camera), animate);
    return true;
}

namespace {
bool sameOrbit(const OrbitCamera &a, const OrbitCamera &b)
{
    return a.target == b.target && a.yawDeg == b.yawDeg && a.pitchDeg == b.pitchDeg &&
           a.distance == b.distance && a.fovDeg == b.fovDeg;
}
} // namespace

void CameraController::frameCharacter()
{
    // Pressed again while the view is still the pose's framing (no turn, pan or zoom since), it
    // frames the whole sequence: a jump or a walk that leaves the pose's view comes into it.
    const bool again = mPoseFraming && sameOrbit(*mPoseFraming, destination());
    const OrbitCamera to = framed(destination(), again);
    setOrbit(to, true);
    mPoseFraming.reset();
    if (!again)
        mPoseFraming = to;
}

OrbitCamera CameraController::framed(const OrbitCamera &from, bool wholeSequence) const
{
    OrbitCamera to = from;
    const Character *character = mDocument->character();
    if (!character)
        return to;
    Eigen::AlignedBox3d box = characterBounds(*character, mDocument->pose());
    // An opened project plays in the view it opens with: a jump's apex must not leave it. Every
    // frame, not only the keys: smooth interpolation can overshoot a key (at most 240 samples).
    if (wholeSequence && !mDocument->project().keyframes.empty()) {
        const int length = std::max(mDocument->project().length, 1);
        const int step = std::max(1, length / 240);
        for (int frame = 0; frame < length; frame += step)
            box.extend(characterBounds(*character, mDocument->poseAt(frame)));
        // A little room: the framing fits the box's outline, and a moving figure near the top
        // edge reads as cut off even when its mesh is just inside.
        const Vec3 pad = 0.06 * box.sizes();
        box.extend(box.min() - pad);
        box.extend(box.max() + pad);
    }
    to.frame(box, mViewport);
    return to;
}

void CameraController::requestFraming(bool now)
{
    mNeedsFraming = true;
    if (now)
        advance();
}

void CameraController::mapWorld(const WorldMapping &mapping)
{
    if (mNeedsFraming)
        return; // never framed yet: the pending framing frames the new character
    const OrbitCamera to = mappedOrbit(destination(), mapping); // a glide's end: where the user asked to be
    mTransition.stop();
    if (mPoseFraming)
        mPoseFraming = mappedOrbit(*mPoseFraming, mapping);
    moveTo(to);
}

void CameraController::advance()
{
    if (mNeedsFraming && mDocument->character()) {
        mNeedsFraming = false;
        mTransition.stop();
        moveTo(framed(mOrbit, true));
    }
    if (!mTransition.isActive()) {
        mTransitionTicks.stop();
        return;
    }
    mOrbit = mTransition.at(static_cast<double>(mTransitionClock.elapsed()));
    if (!mTransition.isActive())
        mTransitionTicks.stop();
    emit changed();
}

} // namespace linea
