#pragma once
// solve/: the line-of-action solver: correspondence (§3), pose problem (1), body-line choice (§4)
// and the replay of a keyframe's stroke history.

#include "solve/correspondence.h"
#include "solve/linesetup.h"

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
    int samplesPerBone = 4;       ///< n of the appendix (n + 1 samples a bone), 1..kMaxSamplesPerBone
    double positionWeight = 1.0;  ///< lambda^x
    double tangentWeight = 4.0;   ///< lambda^T: larger, "tangents should prevail over positions" (§2)
    double principalFactor = 2.5; ///< lower legs, spine, head, forearms (§2, "principal bones")
    /// Tangent weight of the non-principal bones (pelvis, clavicles, feet) on a rig that has
    /// principal bones; 0: they lie across the LOA and their tangents slide the line (solver.md).
    double nonPrincipalTangentFactor = 0;
    /// The same in the all-tangent energy the body-line choice scores with (1: as principal-free
    /// bones). At 1 the hip bone's tangent, across the line, decided between the two legs: an S
    /// whose lower bow heads over the other leg scored that leg's line better (bench: Auto right
    /// 95.0 % at 1, 97.0 % at 0.25, 75.7 % at 0; docs/solver.md, "Body-line choice").
    double scoreNonPrincipalTangentFactor = 0.25;
    int maxIterations = 60;           ///< Levenberg-Marquardt iterations (each one also updates the warp)
    double functionTolerance = 1e-5;  ///< stop when an accepted step lowers the energy by less (relative)
    double gradientTolerance = 1e-10; ///< stop when max |gradient| falls below
    double stepTolerance = 1e-8;      ///< stop when the step's norm falls below (radians / units)
    double initialDamping = 1e-3;     ///< lambda of Levenberg-Marquardt, relative to diag(J^T J)
    /// The floor's weight (issue 13): energy floorWeight x (depth under the floor / height)^2, so
    /// a joint 1 % of the height under it costs 0.1, a hundred times a close fit's energy.
    double floorWeight = 1000.0;
    double pinWeight = 1000.0;        ///< the same for a held joint's distance to its pin
    /// A planted limb lets go when the line, converged without the one-sided terms, lifts its
    /// upper joint (hip) higher and farther than the limb reaches by more than this share of the
    /// height: a stroke drawn over a jump lifts the body off the floor, feet and all.
    double releaseBeyond = 0.05;
    /// Limb lines (issue 15): the weight of a bone's position sample and of its tangent
    /// sub-interval at an interior joint of the line, as a factor. A drawn line rounds each
    /// joint it bends at: near the joint its points lie inside the corner and its tangent is
    /// already turning towards the next bone, so fitting them turns both bones into the corner.
    /// A limb's few bones bend up to 120 degrees at one or two joints, where a full line spreads
    /// its bend over many (docs/solver.md, "Limb lines": bench joint error 1.03 % -> 0.67 %).
    /// The tangent goes (0: no tangent sub-interval touches an interior joint); the position
    /// sample keeps half its weight: the joint's place on the stroke still holds the line's
    /// length, and without it the limb fits the stroke less closely (adherence).
    double limbCornerPosition = 0.5;
    double limbCornerTangent = 0.0;
    /// The position weight of the line's two end tips, as a factor, when the stroke is as long
    /// as the line would be drawn (PoseSolver::drawnLine of the start pose). A stroke traced
    /// over the body starts and ends where the line does, but its rounded corners are shorter
    /// than the bones: at a hairpin (a head-to-hand line down the neck and back up the collar, a
    /// hand-to-hand line from the side) the line's spare length went to its ends, the whole
    /// line sliding past the stroke's start (docs/solver.md, "Ends": joint error 0.88 / 2.14 %
    /// -> 0.81 / 1.76 %, worse than rest 5 -> 2). A stroke drawn longer or shorter than the
    /// body cannot meet both its ends with rigid bones: its shape rules, and the factor fades
    /// to 1 as |ln(stroke length / drawn length)| goes from endTipBand / 2 to endTipBand.
    double endTipPosition = 8.0;
    double endTipBand = 0.1;
    /// The same on a secondary stroke's line (joints locked by the line of action). Its locked
    /// part cannot move, so nothing but the free end places the moved arm or leg along the
    /// stroke, and where the locked part doubles back (the chest's hairpin, rounded and shorter
    /// in the stroke) the free part slid past the stroke's end (bench: secondary joint error
    /// 0.60 / 1.50 % -> 0.51 / 1.34 % of the line at 32; at 64 a shoulder shrugs into the head).
    double lockedEndTipPosition = 32.0;
    bool useCorrespondence = true;    ///< solve problem (2) between steps; false: fixed bone-length warp
    /// Jacobian by central differences of the residuals instead of the analytic one (the
    /// reference solver's; slower, and a check of the analytic derivatives).
    bool numericJacobian = false;
    CorrespondenceOptions correspondence;

    /**
     * The plain reference solver the paper's is measured against (docs/solver.md, "Measuring"):
     * arc-length-proportional correspondence (no warp), every bone's position and tangent with
     * the same weight, numeric-Jacobian Levenberg-Marquardt, the same unknowns.
     */
    static PoseSolverOptions reference()
    {
        PoseSolverOptions o;
        o.useCorrespondence = false;
        o.principalFactor = 1.0;
        o.nonPrincipalTangentFactor = 1.0;
        o.numericJacobian = true;
        o.limbCornerPosition = o.limbCornerTangent = 1.0;
        o.endTipPosition = o.lockedEndTipPosition = 1.0;
        return o;
    }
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
    /** Energy (1) with a tangent term on every bone, the offsets included (the choice's score). */
    double allTangentEnergy(const LineSetup &setup, const LineState &state);
    /** Energy (1) of a state with its current warp (no side effects on the state). */
    double energy(const LineSetup &setup, const LineState &state);
    /** The pose a state describes: world' = R_a(theta) world, turned back into local rotations. */
    void writePose(const LineSetup &setup, const LineState &state, const Pose &startPose, Pose &out) const;
    /** World transforms of every joint for a state (into a caller-sized span). */
    void worldTransforms(const LineSetup &setup, const LineState &state, std::span<RigidTransform> out) const;
    /** A line's projection as a hand draws it: corners rounded by two corner-cutting passes, ends kept. */
    struct DrawnLine {
        double length = 0;           ///< pixels
        Vec2 centre = Vec2::Zero();  ///< the mean of its vertices (pixels)
    };
    /** The drawn line of a state, or of the start pose when `state` is null. */
    DrawnLine drawnLine(const LineSetup &setup, const LineState *state) const;
    /**
     * Iterates a state to convergence again with a fresh iteration budget, after its setup changed
     * (LineSetup::lineScale: StrokeSolver::matchStrokeSize). Its iteration count keeps growing.
     */
    void reconverge(const LineSetup &setup, LineState &state);
    /** World positions of the line's nodes for the last evaluated state. */
    std::span<const Vec3> nodePositions(const LineSetup &setup) const { return {mPos.data(), size_t(setup.nodeCount)}; }
    /** The samples of the line for the last evaluated state (pixels over stroke length). */
    std::span<const Vec2> samples(const LineSetup &setup) const { return {mSample.data(), size_t(setup.sampleCount)}; }

private:
    using RowBlock = Eigen::Matrix<double, 2, kMaxLineParams>; ///< d(pixel)/d(params); first P columns used
    using ParamMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLineParams, kMaxLineParams>;
    using ParamVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLineParams, 1>;

    /// Places the line's nodes for a state and samples the line (mSample): pixels over the
    /// stroke's length.
    void computeNodes(const LineSetup &setup, const LineState &state);
    /// The nodes' world positions and accumulated angles for a state.
    static void placeNodes(const LineSetup &setup, const LineState &state, std::array<Vec3, kMaxLineJoints> &pos,
                           std::array<double, kMaxLineJoints> &phi);
    void updateWarp(const LineSetup &setup, LineState &state, int iterations);
    /// Energy (1) of the state computeNodes sampled; with withJacobian, also J^T J and the
    /// gradient; with residuals, writes every weighted residual there.
    double accumulate(const LineSetup &setup, const LineState &state, bool withJacobian, double *residuals = nullptr);
    /// J^T J and the gradient by central differences of the residuals (numericJacobian).
    double accumulateNumeric(const LineSetup &setup, const LineState &state);
    int residualCount(const LineSetup &setup) const;
    /// The floor's and the pins' residuals (groundterms.cpp), added like accumulate's.
    double accumulatePoints(const LineSetup &setup, const LineState &state, bool withJacobian, double *&residuals);
    Vec3 pointPosition(const LineSetup &setup, const LineState &state, const LineSetup::Point &point) const;
    void preparePoints(const LineProblem &problem, LineSetup &setup);
    /// A limb line's bones take the corner factors at its interior joints (Bone::rootA, rootB).
    void markLimbCorners(LineSetup &setup) const;
    /// Bone::rootA of the first and rootB of the last active bone: PoseSolverOptions::endTipPosition
    /// (lockedEndTipPosition on a line with locked joints).
    void weighEndTips(LineSetup &setup, bool locked) const;
    bool oneSidedViolated(const LineSetup &setup, const LineState &state);
    void releaseLifted(const LineSetup &setup, LineState &state);
    bool lmStep(const LineSetup &setup, LineState &state, double &energy, double &stepNorm);

    PoseSolverOptions mOptions;
    bool mAllTangents = false; ///< accumulate with Bone::wtAll
    std::array<Vec3, kMaxLineJoints> mPos{};
    std::array<double, kMaxLineJoints> mPhi{};
    std::array<Vec2, kMaxLineSamples> mSample{}; ///< the line's samples, bone after bone
    std::array<WarpBone, kMaxLineJoints> mWarpBones{};
    ParamMatrix mJtJ, mSystem;
    ParamVector mGrad, mStep;
    Eigen::LDLT<ParamMatrix> mLdlt;
    LineState mTrial;
    std::vector<unsigned char> mBelowLocked; ///< per joint, sized once per skeleton
    std::vector<int> mNodeOf;                ///< per joint: its line node, or -1 (prepare)
    std::vector<RigidTransform> mWorld;      ///< per joint, for callbacks
    std::vector<double> mResidual, mResidualPlus, mResidualMinus; ///< numeric Jacobian, sized in prepare
    Eigen::MatrixXd mJacobian;
};

} // namespace linea
