#pragma once
// solve/: the line-of-action solver: correspondence (§3), pose problem (1), body-line choice (§4)
// and the replay of a keyframe's stroke history.

#include "math/camera.h"
#include "skeleton/skeleton.h"
#include "solve/correspondence.h"
#include "stroke/hermitefit.h"

#include <Eigen/Cholesky>

#include <array>
#include <functional>
#include <span>
#include <vector>

namespace linea {

/**
 * Weights and stopping rules of problem (1) (paper §2 and appendix). Position residuals are
 * pixels divided by the stroke's length; tangent residuals are differences of unit vectors; the
 * energy reported is the weighted sum divided by the sum of the weights, so it is comparable
 * between body lines with different numbers of bones.
 */
struct PoseSolverOptions {
    int samplesPerBone = 4;       ///< n of the appendix (n + 1 samples a bone), 1..8
    double positionWeight = 1.0;  ///< lambda^x
    double tangentWeight = 4.0;   ///< lambda^T: larger, "tangents should prevail over positions" (§2)
    double principalFactor = 2.5; ///< lower legs, spine, head, forearms (§2, "principal bones")
    /// Tangent weight of the non-principal bones (pelvis, clavicles, feet) on a rig that has
    /// principal bones; 0: they lie across the LOA and their tangents slide the line (solver.md).
    double nonPrincipalTangentFactor = 0;
    int maxIterations = 60;           ///< Levenberg-Marquardt iterations (each one also updates the warp)
    double functionTolerance = 1e-5;  ///< stop when an accepted step lowers the energy by less (relative)
    double gradientTolerance = 1e-10; ///< stop when max |gradient| falls below
    double stepTolerance = 1e-8;      ///< stop when the step's norm falls below (radians / units)
    double initialDamping = 1e-3;     ///< lambda of Levenberg-Marquardt, relative to diag(J^T J)
    bool useCorrespondence = true;    ///< solve problem (2) between steps; false: fixed bone-length warp
    CorrespondenceOptions correspondence;
};

constexpr int kMaxLineJoints = 64;               ///< longest body line the solver takes
constexpr int kMaxLineParams = kMaxLineJoints + 2; ///< one angle a rotating joint, plus (u, v)

/** What one body-line solve is given. Spans must outlive the LineSetup built from them. */
struct LineProblem {
    const Skeleton *skeleton = nullptr;
    std::span<const RigidTransform> startWorld; ///< world transforms of the starting pose
    Vec3 startRoot = Vec3::Zero();              ///< the starting pose's root
    std::span<const int> path;                  ///< joints in stroke order: path[0] is at the stroke's start
    std::span<const unsigned char> principal;   ///< optional, per joint: the bone parent(j) -> j is principal
    std::span<const unsigned char> locked;      ///< optional, per joint: must not move (secondary strokes)
    Camera camera;
    Viewport viewport;
    const ArcLengthCurve *curve = nullptr;      ///< the fitted LOA, already in stroke order
    bool moveRoot = true;                       ///< false for secondary strokes
};

/** A body line prepared for solving: fixed-size, built once, reusable for many iterations. */
struct LineSetup {
    struct Bone {
        int a = 0, b = 0;    ///< node indices (b = a + 1)
        int pivot = 0;       ///< the node whose rotation orients the bone (the tree parent of the two)
        double ds = 0;       ///< share of the body-line coordinate (in-plane length fraction)
        double wx = 0, wt = 0; ///< lambda^x_i, lambda^T_i after the principal and in-plane factors
        bool active = false; ///< zero-length bones are skipped
        int warp = -1;       ///< index among the active bones (the warp's order)
    };
    const Skeleton *skeleton = nullptr;
    std::span<const RigidTransform> startWorld;
    Vec3 startRoot = Vec3::Zero();
    Projector projector{Camera{}, Viewport{}};
    const ArcLengthCurve *curve = nullptr;
    Vec3 axis = Vec3::UnitZ(), right = Vec3::UnitX(), up = Vec3::UnitY();
    double scale = 1;        ///< stroke length in pixels: positions are divided by it
    double totalWeight = 1;
    bool moveRoot = true;
    int nodeCount = 0, lcaNode = 0, boneCount = 0, slotCount = 0, activeBones = 0, freeSlots = 0;
    std::array<int, kMaxLineJoints> joint{};      ///< skeleton joint of each node
    std::array<Vec3, kMaxLineJoints> start{};     ///< its starting world position
    std::array<int, kMaxLineJoints> parentNode{}; ///< tree parent within the line (-1 for the lca)
    std::array<int, kMaxLineJoints> slot{};       ///< unknown angle index of the node, or -1
    std::array<int, kMaxLineJoints> slotNode{};
    std::array<unsigned char, kMaxLineJoints> slotFree{};
    std::array<Bone, kMaxLineJoints> bones{};
};

/** The unknowns of one body line and the warp, plus the solver's state between calls. */
struct LineState {
    std::array<double, kMaxLineJoints> theta{}; ///< angle about the viewing-plane axis, per slot
    double u = 0, v = 0;                        ///< root translation along the camera's right and up
    std::array<double, 2 * kMaxLineJoints> warp{}; ///< [w_i^0, w_i^1] per bone (appendix)
    double damping = 1e-3;
    double energy = 0;
    int iterations = 0;
    bool converged = false;
    bool started = false;
};

/** What the per-iteration callback sees: the canvas can draw the pose converging. */
struct IterationInfo {
    int iteration = 0;
    double energy = 0;
    std::span<const RigidTransform> world; ///< every joint's current world transform
};
/** Return false to stop the solve early. */
using IterationCallback = std::function<bool(const IterationInfo &)>;

struct LineSummary {
    double initialEnergy = 0, finalEnergy = 0;
    int iterations = 0;
    bool converged = false;
};

/**
 * Problem (1) on one body line, solved by Levenberg-Marquardt with analytic derivatives, with
 * problem (2) (the warp) solved between its steps. Unknowns: theta_i about the viewing-plane axis
 * a (§5) for every joint that orients a non-zero bone of the line, and the root translation
 * (u, v). Rotating joint j by theta about a moves its subtree, so d p / d theta_j = a x (p - p_j)
 * for every point p below j (chained with Projector::jacobian). All workspaces are fixed-size
 * members: a solve allocates nothing; reuse one PoseSolver for many solves.
 */
class PoseSolver
{
public:
    explicit PoseSolver(PoseSolverOptions options = {});

    const PoseSolverOptions &options() const { return mOptions; }
    PoseSolverOptions &options() { return mOptions; }

    /** Builds the line's setup; errors name the problem (line too long, no movable bone...). */
    Status prepare(const LineProblem &problem, LineSetup &setup);
    /** Initialises the state: zero angles, warp by in-plane bone lengths, first warp solve. */
    void start(const LineSetup &setup, LineState &state);
    /**
     * Runs up to `iterations` more iterations (or to convergence). The callback, when set, is
     * called after every iteration with the full skeleton's world transforms.
     */
    void iterate(const LineSetup &setup, LineState &state, int iterations,
                 const IterationCallback &callback = {});
    /** prepare + start + iterate to convergence, and writes the final pose into out. */
    Expected<LineSummary> solve(const LineProblem &problem, Pose &out, const IterationCallback &callback = {});

    /**
     * E_kappa + E_C of the state's warp (problem (2) without its closest-point term): how far the
     * correspondence had to bend, stretch or collapse. The body-line choice adds it to energy (1).
     */
    double warpRegularisation(const LineSetup &setup, const LineState &state);
    /** Energy (1) of a state with its current warp (no side effects on the state). */
    double energy(const LineSetup &setup, const LineState &state);
    /** The pose a state describes: world' = R_a(theta) world, turned back into local rotations. */
    void writePose(const LineSetup &setup, const LineState &state, const Pose &startPose, Pose &out) const;
    /** World transforms of every joint for a state (into a caller-sized span). */
    void worldTransforms(const LineSetup &setup, const LineState &state, std::span<RigidTransform> out) const;
    /** World positions of the line's nodes for the last evaluated state. */
    std::span<const Vec3> nodePositions(const LineSetup &setup) const { return {mPos.data(), size_t(setup.nodeCount)}; }

private:
    void computeNodes(const LineSetup &setup, const LineState &state);
    void updateWarp(const LineSetup &setup, LineState &state, int iterations);
    double accumulate(const LineSetup &setup, const LineState &state, bool withJacobian);
    bool lmStep(const LineSetup &setup, LineState &state, double &energy, double &stepNorm);
    void notify(const LineSetup &setup, const LineState &state, const IterationCallback &callback);

    using ParamMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLineParams, kMaxLineParams>;
    using ParamVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLineParams, 1>;
    static constexpr int kMaxSub = 9; // n + 1 with n <= 8

    PoseSolverOptions mOptions;
    std::array<Vec3, kMaxLineJoints> mPos{};
    std::array<double, kMaxLineJoints> mPhi{};
    std::array<std::array<Vec2, kMaxSub>, kMaxLineJoints> mPix{};
    std::array<WarpBone, kMaxLineJoints> mWarpBones{};
    std::array<int, kMaxLineJoints> mWarpIndex{};
    ParamMatrix mJtJ, mSystem;
    ParamVector mGrad, mStep;
    Eigen::LDLT<ParamMatrix> mLdlt;
    LineState mTrial;
    std::vector<unsigned char> mBelowLocked; ///< per joint, sized once per skeleton
    std::vector<RigidTransform> mWorld;      ///< per joint, for callbacks
};

} // namespace linea
