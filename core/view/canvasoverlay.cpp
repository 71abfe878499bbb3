#include "view/canvasoverlay.h"

#include "stroke/hermitefit.h"
#include "stroke/strokeprep.h"
#include "view/orbitcamera.h"

#include <cmath>

namespace linea {

namespace {

constexpr double kBoneWidthPx = 6.0;
constexpr double kCurveWidthPx = 2.5;
constexpr double kHistoryWidthPx = 2.0;
constexpr double kPinDotPx = 3.0, kPinRingPx = 8.0, kContactRadiusPx = 3.0;

/** A stroke's pixels in the overlay's view, or nothing when it was drawn from another camera. */
std::vector<Vec2> inThisView(const Stroke &s, std::span<const Vec2> points, const CanvasOverlayInput &in)
{
    const auto map = pixelMapping(s.camera, s.viewport, in.camera, in.viewport);
    if (!map)
        return {};
    std::vector<Vec2> out(points.begin(), points.end());
    for (Vec2 &p : out)
        p = (*map)(p);
    return out;
}

/** Where a stroke's line is in depth: its solved body line's joints as shown, else its camera's target. */
Vec3 strokeAnchor(const Stroke &s, const CanvasOverlayInput &in)
{
    const BodyLine *line = in.character && s.result ? in.character->findBodyLine(s.result->bodyLine) : nullptr;
    Vec3 sum = Vec3::Zero();
    int count = 0;
    if (line)
        for (const int j : line->joints)
            if (j >= 0 && j < static_cast<int>(in.joints.size())) {
                sum += in.joints[j];
                ++count;
            }
    return count ? Vec3(sum / count) : s.camera.target;
}

void appendHistory(std::vector<OverlayVertex> &out, const std::vector<Stroke> &strokes,
                   const CanvasOverlayInput &in)
{
    // From the shot camera the history is the shot's: strokes of depth edits drawn from other
    // views are lifted into it, in another colour; any other view shows its own strokes only.
    const bool fromShot = in.shot && isShotView(*in.shot, in.camera);
    for (const Stroke &s : strokes) {
        std::vector<Vec2> pixels = inThisView(s, s.points, in);
        if (!pixels.empty() || !fromShot) {
            appendPolyline(out, pixels, kHistoryWidthPx, overlaycolors::kHistory);
            continue;
        }
        pixels = liftedStrokePixels(s, s.points, strokeAnchor(s, in), in.camera, in.viewport);
        appendPolyline(out, pixels, kHistoryWidthPx, overlaycolors::kHistoryLifted);
    }
}

/** The body line's joints on screen, as a polyline with a disc at every joint. */
void appendBodyLine(std::vector<OverlayVertex> &out, const CanvasOverlayInput &in, const std::string &id,
                    const Rgba &color, double width)
{
    const BodyLine *line = in.character ? in.character->findBodyLine(id) : nullptr;
    if (!line)
        return;
    std::vector<Vec2> pixels;
    // An extremity's own tip (a head carrying a face, a hand its fingers) beyond the line's last
    // joint, where the pose on screen puts it.
    std::vector<RigidTransform> rest;
    auto addTip = [&](const LineTip &tip) {
        if (!tip.present() || tip.joint >= static_cast<int>(in.skinning.size()))
            return;
        if (rest.empty())
            rest = restWorldTransforms(in.character->skeleton);
        pixels.push_back(projectToPixels(in.camera, in.viewport, in.skinning[tip.joint].apply(tip.position(rest[tip.joint]))));
    };
    addTip(line->tips[0]);
    for (const int j : line->joints)
        if (j >= 0 && j < static_cast<int>(in.joints.size()))
            pixels.push_back(projectToPixels(in.camera, in.viewport, in.joints[j]));
    addTip(line->tips[1]);
    appendPolyline(out, pixels, width, color);
    for (const Vec2 &p : pixels)
        appendDisc(out, p, width * 0.75, color);
}

/** Index of the keyframe's last stroke of a kind with a result, or -1. */
int lastSolved(const Keyframe &key, StrokeKind kind)
{
    for (int i = static_cast<int>(key.strokes.size()) - 1; i >= 0; --i)
        if (key.strokes[i].kind == kind && key.strokes[i].result)
            return i;
    return -1;
}

void appendLineOfAction(std::vector<OverlayVertex> &out, const CanvasOverlayInput &in)
{
    const Keyframe &key = *in.keyframe;
    const int loa = lastSolved(key, StrokeKind::LineOfAction);
    const int last = key.strokes.empty() ? -1 : static_cast<int>(key.strokes.size()) - 1;
    const auto draw = [&](int i) {
        const Stroke &s = key.strokes[i];
        if (!s.result)
            return;
        appendBodyLine(out, in, s.result->bodyLine, overlaycolors::kSolvedBones, kBoneWidthPx);
        // The drawn curve only means something in the view it was drawn in; elsewhere the
        // yellow bones are the line of action, projected from the pose (paper Fig. 9).
        appendPolyline(out, inThisView(s, fittedCurvePixels(s), in), kCurveWidthPx, overlaycolors::kCurve);
    };
    if (loa >= 0)
        draw(loa);
    if (last >= 0 && last != loa) // a secondary line after it: its bones too
        draw(last);
}

/** A circle outline of `width` pixels (a closed polyline). */
void appendRing(std::vector<OverlayVertex> &out, const Vec2 &centre, double radius, double width,
                const Rgba &color)
{
    constexpr int kSides = 24;
    std::vector<Vec2> ring;
    for (int k = 0; k <= kSides + 1; ++k) { // one side past closing, so the join is mitred too
        const double a = 2 * M_PI * k / kSides;
        ring.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
    }
    appendPolyline(out, ring, width, color);
}

/** Pins as a ring around a dot, contacts as a small square-ish dot; the hovered joint as a thin ring. */
void appendGrounding(std::vector<OverlayVertex> &out, const CanvasOverlayInput &in)
{
    for (const Vec3 &c : in.contacts)
        appendDisc(out, projectToPixels(in.camera, in.viewport, c), kContactRadiusPx,
                   overlaycolors::kContact);
    for (const Vec3 &pin : in.pins) {
        const Vec2 at = projectToPixels(in.camera, in.viewport, pin);
        appendDisc(out, at, kPinDotPx, overlaycolors::kPin);
        appendRing(out, at, kPinRingPx, 2.0, overlaycolors::kPin);
    }
    if (in.hoveredJoint >= 0 && in.hoveredJoint < static_cast<int>(in.joints.size()))
        appendRing(out, projectToPixels(in.camera, in.viewport, in.joints[in.hoveredJoint]), kPinRingPx + 3,
                   1.5, overlaycolors::kHoveredJoint);
}

} // namespace

std::optional<PixelMapping> pixelMapping(const Camera &a, const Viewport &va, const Camera &b,
                                         const Viewport &vb)
{
    if (!sameCamera(a, b) || !(va.height > 0) || !(vb.height > 0))
        return std::nullopt;
    return PixelMapping{Vec2(va.width / 2, va.height / 2), Vec2(vb.width / 2, vb.height / 2),
                        vb.height / va.height};
}

std::vector<Vec2> fittedCurvePixels(const Stroke &stroke, int samples)
{
    auto prepared = prepareStroke(stroke.points);
    if (!prepared || prepared->samples.size() < 3)
        return {};
    const LoaCurve curve = fitLoaCurve(prepared->samples);
    std::vector<Vec2> out;
    for (int k = 0; k <= samples; ++k)
        out.push_back(curve.position(double(k) / samples));
    return out;
}

std::vector<OverlayVertex> buildCanvasOverlay(const CanvasOverlayInput &in)
{
    std::vector<OverlayVertex> out;
    if (in.keyframe && in.showHistory) {
        appendHistory(out, in.keyframe->strokes, in);
    }
    if (in.keyframe && in.showLineOfAction)
        appendLineOfAction(out, in);
    if (!in.hoveredLine.empty())
        appendBodyLine(out, in, in.hoveredLine, overlaycolors::kHoveredBones, kBoneWidthPx + 2);
    appendGrounding(out, in);
    if (in.stroke.size() > 1)
        appendPolyline(out, in.stroke, in.strokeWidths, overlaycolors::kStroke);
    return out;
}

} // namespace linea
