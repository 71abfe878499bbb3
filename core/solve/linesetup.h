#pragma once
// solve/: the line-of-action solver: correspondence (§3), pose problem (1), body-line choice (§4)
// and the replay of a keyframe's stroke history. This header: what one body-line solve is
// given, and the fixed-size data it prepares and iterates on.

#include "math/camera.h"
#include "skeleton/bodylines.h"
#include "skeleton/skeleton.h"
#include "stroke/hermitefit.h"

#include <array>
#include <utility>
#include <span>
#include <vector>

namespace linea {

constexpr int kMaxLineJoints = 64;                 ///< longest body line the solver takes
constexpr int kMaxLineParams = kMaxLineJoints + 2; ///< one angle a rotating joint, plus (u, v)
constexpr int kMaxSamplesPerBone = 8;              ///< n of the appendix, at most
constexpr int kMaxLineSamples = kMaxLineJoints * kMaxSamplesPerBone + 1;

/** What one body-line solve is given. Spans must outlive the LineSetup built from them. */
struct LineProblem {
    const Skeleton *skeleton = nullptr;
    std::span<const RigidTransform> startWorld; ///< world transforms of the starting pose
    Vec3 startRoot = Vec3::Zero();              ///< the starting pose's root
    std::span<const int> path;                  ///< joints in stroke order: path[0] is at the stroke's start
    /// The extremities' own tips beyond path.front() (tips[0]) and path.back() (tips[1]), in
    /// stroke order (BodyLine::tips): virtual nodes that ride with their joint (issue 26).
    std::array<LineTip, 2> tips{};
    /// Whether each tip's bone is principal (the head's own bone is; a hand's or a foot's is not).
    std::array<unsigned char, 2> tipPrincipal{};
    std::span<const unsigned char> principal;   ///< optional, per joint: the bone parent(j) -> j is principal
    std::span<const unsigned char> locked;      ///< optional, per joint: must not move (secondary strokes)
    Camera camera;
    Viewport viewport;
    const ArcLengthCurve *curve = nullptr;      ///< the fitted LOA, already in stroke order
    bool moveRoot = true;                       ///< false for secondary strokes
    /// A limb line (issue 15): its bones' ends at the line's interior joints weigh
    /// PoseSolverOptions::limbCornerPosition / limbCornerTangent (LineSetup::Bone::rootA).
    bool limb = false;
    /// The floor as a limit (issue 13): no joint that moves with the line goes below y = 0,
    /// except the ones marked in `floorSkip` (limbs a second stage plants, PlantedLimbs).
    bool floor = false;
    std::span<const unsigned char> floorSkip;   ///< optional, per joint
    /// Optional, per joint: the lowest it may go. A foot's joints stand at their rest height (the
    /// heel and sole are under the ankle: an ankle on y = 0 would put the heel through the floor).
    std::span<const double> floorHeights;
    double height = 1;                          ///< the character's height: the floor's unit
    /// Joints held at a world position (pins on the line or riding with it): in-plane residuals.
    std::span<const std::pair<int, Vec3>> held;
    /// A planted limb's upper joint (hip, shoulder) kept within reach of where its end is held,
    /// so that the IK stage can put the end back (a one-sided term, like the floor).
    struct Tether {
        int joint = -1;
        Vec3 target = Vec3::Zero();
        double reach = 0;
        bool mayLetGo = true; ///< a foot's floor contact (not a hand's, not a pin): PoseSolverOptions::releaseBeyond
    };
    std::span<const Tether> tethers;
};

/**
 * A body line prepared for solving: built once, reusable for many iterations. The line is
 * sampled along its body coordinate s: n sub-samples a bone (appendix), consecutive bones
 * sharing their common node's sample.
 */
struct LineSetup {
    struct Bone {
        int a = 0, b = 0;      ///< node indices (b = a + 1)
        int pivot = 0;         ///< the node whose rotation orients the bone (the tree parent of the two)
        double ds = 0;         ///< share of the body-line coordinate (in-plane length fraction)
        double wx = 0, wt = 0; ///< lambda^x_i, lambda^T_i per sample, after the principal and in-plane factors
        double wtAll = 0;      ///< lambda^T_i with a tangent on every bone (the choice's score)
        bool active = false;   ///< zero-length bones are skipped
        int warp = -1;         ///< index among the active bones (the warp's order)
        int firstSample = 0;   ///< its n + 1 samples are firstSample .. firstSample + n
        /// Square roots of the weight factors on the position sample ([0]) and the tangent
        /// sub-interval ([1]) at node a (rootA) and node b (rootB): below 1 at a limb line's
        /// interior joints, where a drawn line rounds the corner (PoseSolverOptions::limbCornerPosition).
        std::array<double, 2> rootA{1, 1}, rootB{1, 1};
        /// Residual factor of position sample j (0..n) and of tangent sub-interval j (0..n-1).
        double positionRoot(int j, int n) const { return (j == 0 ? rootA[0] : 1.0) * (j == n ? rootB[0] : 1.0); }
        double tangentRoot(int j, int n) const { return (j == 0 ? rootA[1] : 1.0) * (j == n - 1 ? rootB[1] : 1.0); }
        /// The sums of the weight factors over the bone: n + 1 and n without corners, exactly.
        double positionShare(int n) const { return n - 1 + rootA[0] * rootA[0] + rootB[0] * rootB[0]; }
        double tangentShare(int n) const
        {
            const double a = rootA[1] * rootA[1], b = rootB[1] * rootB[1];
            return n >= 2 ? n - 2 + a + b : a * b;
        }
    };
    const Skeleton *skeleton = nullptr;
    std::span<const RigidTransform> startWorld;
    Vec3 startRoot = Vec3::Zero();
    Projector projector{Camera{}, Viewport{}};
    const ArcLengthCurve *curve = nullptr;
    Vec3 axis = Vec3::UnitZ(), right = Vec3::UnitX(), up = Vec3::UnitY();
    double scale = 1; ///< stroke length in pixels: positions are divided by it
    /// The line matched at another size: its projection scaled by lineScale about lineCentre
    /// (pixels) before it meets the stroke (StrokeSolver::matchStrokeSize).
    double lineScale = 1;
    Vec2 lineCentre = Vec2::Zero();
    double totalWeight = 1;
    bool moveRoot = true;
    int nodeCount = 0, lcaNode = 0, boneCount = 0, slotCount = 0, activeBones = 0, freeSlots = 0;
    int sampleCount = 0;                          ///< samples along the line
    std::array<int, kMaxLineJoints> joint{};      ///< skeleton joint of each node (a tip: the joint it rides with)
    std::array<unsigned char, kMaxLineJoints> tip{}; ///< the node is an extremity's tip, no joint of its own
    std::array<Vec3, kMaxLineJoints> start{};     ///< its starting world position
    std::array<int, kMaxLineJoints> parentNode{}; ///< tree parent within the line (-1 for the lca)
    std::array<int, kMaxLineJoints> slot{};       ///< unknown angle index of the node, or -1
    std::array<int, kMaxLineJoints> slotNode{};
    std::array<unsigned char, kMaxLineJoints> slotFree{};
    std::array<Bone, kMaxLineJoints> bones{};
    /// A joint the floor or a pin watches: it rides with line node `anchor` (the nearest line
    /// joint at or above it; -1: with the root alone), `offset` from it in the start pose.
    struct Point {
        int joint = 0, anchor = -1;
        Vec3 offset = Vec3::Zero();
        enum Kind : unsigned char { Floor, Pin, Tether } kind = Floor;
        Vec3 target = Vec3::Zero();  ///< Pin: where it is held (in the viewing plane); Tether: the end's place
        double reach = 0;            ///< Tether: the farthest it may be from target
        double floor = 0;            ///< Floor: the lowest it may go
        int tether = -1;             ///< Tether: its index in LineProblem::tethers
        double startHeight = 0;      ///< Tether: the joint's height in the start pose
    };
    std::vector<Point> points;       ///< built by prepare; the loop only reads it
    double pointScale = 1;           ///< 1 / the character's height
};

/** The unknowns of one body line and the warp, plus the solver's state between calls. */
struct LineState {
    std::array<double, kMaxLineJoints> theta{};    ///< angle about the viewing-plane axis, per slot
    double u = 0, v = 0;                           ///< root translation along the camera's right and up
    std::array<double, 2 * kMaxLineJoints> warp{}; ///< [w_i^0, w_i^1] per bone (appendix)
    double damping = 1e-3;
    double energy = 0;
    int iterations = 0;
    bool converged = false;
    bool started = false;
    /// The one-sided terms (floor, tethers) are on: they join once the line has converged
    /// without them and only if it broke one (PoseSolver::iterate). From the start, a foot on
    /// the floor at rest made the first step's kink look like convergence.
    bool oneSided = false;
    /// Bit i: tether i let go (PoseSolverOptions::releaseBeyond); its limb rides with the body.
    unsigned releasedTethers = 0;
    bool keepTethers = false; ///< no tether lets go in this solve
    /// The angles as the line converged before the one-sided terms joined (`oneSided`): the
    /// pose the stroke asks for with no floor. A secondary leg the floor stopped is folded from
    /// it (StrokeSolver::foldFloorLegs) instead of bowing in the viewing plane.
    std::array<double, kMaxLineJoints> freeTheta{};
    bool hasFree = false;
};

/** Rodrigues: v rotated by phi about the unit axis a. */
inline Vec3 turnAbout(const Vec3 &a, double phi, const Vec3 &v)
{
    if (phi == 0)
        return v;
    const double c = std::cos(phi), s = std::sin(phi);
    return v * c + a.cross(v) * s + a * (a.dot(v) * (1 - c));
}

} // namespace linea
