#pragma once
// solve/: the line-of-action solver: correspondence (§3), pose problem (1), body-line choice (§4)
// and the replay of a keyframe's stroke history.

#include "anim/contacts.h"
#include "anim/footlock.h"
#include "anim/jointlimits.h"
#include "character/character.h"
#include "solve/posesolver.h"
#include "stroke/hermitefit.h"
#include "stroke/stroke.h"
#include "stroke/strokeprep.h"

#include <array>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace linea {

/** Everything a stroke solve can be tuned with (docs/solver.md lists the defaults and why). */
struct SolveOptions {
    StrokePrepOptions prep;
    HermiteFitOptions fit;
    PoseSolverOptions solver;
    int coarseIterations = 2;     ///< §4 choice: iterations run on every candidate first
    int fixedCoarseIterations = 2; ///< a given line: iterations on each drawing direction first
    /// Then the best few are converged. One: converging the runner-up and letting the lowest
    /// converged score win took the wrong line more often (bench: Auto right 90.7 % with 2, 96.9 %
    /// with 1, 450 cases), as more joints can always fit a stroke a little better.
    int refineCount = 1;
    double choiceMargin = 0.50;   ///< scores within (1 + margin) x best count as similar (§4)
    /// A line's two drawing directions whose view distances differ by less than this fraction
    /// are a tie the view cannot break: the one needing less turning wins (chooseDirection).
    double directionTie = 0.5;
    /// The choice's score is energy (1) x exp(viewPrior x the start pose's view distance): a line
    /// lying far from the stroke as posed now needs a large change of pose to take it (0: §4 as
    /// written; docs/solver.md, "Body-line choice").
    double viewPrior = 4.0;
    /// Weight of the warp's E_kappa + E_C in the choice's score; 0: energy (1) alone, as in §4
    /// (docs/solver.md, "Body-line choice": the regularisers' common baseline hid the differences).
    double warpScoreWeight = 1.0;
    /// ... and x exp(endPrior x the mean distance of the line's two ends, as posed now, from the
    /// stroke's ends), each end's distance capped at endPriorCap of the stroke's length. From the
    /// front, an S from the head to the left foot whose lower bow crossed over the right leg went
    /// to the right foot's line, the legs crossed (docs/solver.md, "Body-line choice"): the
    /// stroke's end on the left foot is the animator's aim.
    double endPrior = 8.0;
    double endPriorCap = 0.1;
    double allTangentScoreWeight = 3.0;
    double pruneRatio = 2.5;      ///< drop lines whose in-plane length differs from the stroke's by more
    int minFreeSlots = 2;         ///< secondary strokes: a candidate keeps at least this many free joints
    /// ... and this fraction of its rotating joints. 0: the other leg's lines (head to the other
    /// foot, foot to foot) keep 4-5 free joints of 9-12, and at 0.5 Auto could never take them:
    /// their strokes went to an arm, swung down to the leg (bench: sec_auto_right 64 % at 0.5,
    /// 99.5 % at 0, over 300 secondary strokes on three rigs).
    double minFreeFraction = 0.0;
    /// A line of action whose line lies farther from the stroke than this (the mean offset of
    /// its samples from their stroke points, over the stroke's length) first moves the root by
    /// that offset, then bends (StrokeSolver::alignRoot; infinity: never).
    double alignRootBeyond = 0.25;
    bool floor = true; ///< no joint below y = 0 (Project::floor)
    /// A humanoid's knees, elbows and ankles end every solve within their anatomical ranges
    /// (issue 27, anim/jointlimits.h): a line that bends a knee backwards bends it forwards.
    bool jointLimits = true;
    /// Refuse a stroke that lies farther than this many character heights (on screen) from
    /// every joint: a stroke in empty space beside the character is a slip, not a pose.
    double strayDistance = 1.0;
    /// Auto takes a limb line (issue 15: "left_arm", "spine", ...) when the stroke starts within
    /// this fraction of the character's height on screen (at least limbStartPixels) of the
    /// limb's first joint (shoulder, hip, neck, pelvis) and nearer it than any body line's end.
    double limbStartRadius = 0.06;
    double limbStartPixels = 12;
    /// ... and when the stroke is at most this many times the limb's on-screen length (its
    /// length in the viewing plane, or as seen now if longer).
    double limbLengthRatio = 1.4;

    /// A stroke drawn at another size than the body (StrokeSolver::matchStrokeSize). Rigid bones
    /// cannot cover a longer or shorter stroke: the warp spread the difference and problem (1)
    /// bent the line to reach both ends, so its shape left the stroke's (bench, strokes drawn
    /// x0.88 / x1.12: 2.34 % joint error). Once the chosen line has converged, if the stroke is
    /// longer or shorter than the line as drawn by more than |ln(stroke / drawn)| >
    /// rescaleBeyond, and for a shorter stroke also than the start pose's line as drawn by more
    /// than rescaleShorterStartBeyond (a line that doubles back looks shorter drawn than its bones
    /// when it bends: a hand-to-hand line from the side), the line is matched again at the
    /// stroke's size: its shape follows the stroke, and the body keeps its own size.
    double rescaleBeyond = 0.05;
    double rescaleShorterStartBeyond = 0.09;
    /// In full up to this mismatch, fading to none at rescaleNoneBeyond: a line that much longer
    /// or shorter on screen than the stroke is a pose in another depth (a real frame's legs turned
    /// towards the camera), and there the stroke's size is the truth (reach, one target 4.1 % ->
    /// 10.9 % with no fade).
    double rescaleFullUpTo = 0.15;
    double rescaleNoneBeyond = 0.25;
    /// Shorter strokes on secondary lines too: an arm or leg turned towards the camera looks
    /// shorter than ours (reach after six strokes 3.87 % -> 4.20 %, one target fewer within 5 %).
    bool rescaleShorterSecondary = false;

    /** The plain reference solver (PoseSolverOptions::reference()) with the same choice rules. */
    static SolveOptions reference()
    {
        SolveOptions o;
        o.solver = PoseSolverOptions::reference();
        o.rescaleBeyond = std::numeric_limits<double>::infinity();
        return o;
    }
};

/** What a stroke solve decided and how it went. */
struct StrokeSolveSummary {
    StrokeResult result;     ///< chosen body line, direction, final energy (1)
    LoaCurve curve;          ///< the fitted LOA (residual, shape)
    int iterations = 0;      ///< of the winning candidate
    int candidates = 0;      ///< candidates that were solved (after pruning)
    bool converged = false;
};

/**
 * Per joint: 1 when the bone parent(j) -> j is a principal bone of §2 (lower legs, spine, head,
 * forearms). Empty for rigs without a humanoid map.
 */
std::vector<unsigned char> principalBones(const Character &character);

/**
 * Solves one stroke from a starting pose (§2-§5): prepares and fits the stroke, then solves
 * problem (1) on the requested body line, or chooses it (§4): every line in both directions
 * gets coarseIterations, the refineCount best are converged, the lowest score wins, and among
 * lines within choiceMargin of it the one closest to the stroke in view space. The chosen line's
 * drawing direction is then the one closer in view too, unless its score is outside the margin
 * (chooseDirection: the coarse ranking of a symmetric line's two directions is a knife edge).
 * Secondary strokes lock the joints of `primaryLine` (the keyframe's last line of action) and
 * never move the root.
 * Workspaces are kept between calls: reuse one StrokeSolver.
 */
class StrokeSolver
{
public:
    explicit StrokeSolver(SolveOptions options = {});
    const SolveOptions &options() const { return mOptions; }

    Expected<StrokeSolveSummary> solve(const Character &character, const Stroke &stroke, const Pose &start,
                                       std::string_view primaryLine, Pose &out,
                                       const IterationCallback &callback = {});

private:
    struct Candidate {
        int line = 0;      ///< index in character.bodyLines, or in limbLines when `limb`
        bool limb = false;
        bool reversed = false;
        LineSetup setup;
        LineState state;
        double viewDistance = 0;
        double shapeDistance = 0; ///< line of action: viewDistance less the mean offset
        double endDistance = 0;   ///< ViewFit::ends
        bool refined = false; ///< iterated to convergence
        double score = 0; ///< energy (1), weighed by viewPrior (+ warp terms): what the choice compares
    };
    Status buildCandidates(const Character &character, const Stroke &stroke, const Pose &start,
                           std::string_view primaryLine);
    /// Issue 13: the limbs planted at the stroke's start (on the floor or pinned at their end),
    /// and the pins the line itself must hold.
    void findHolds(const Character &character, const Stroke &stroke, const Pose &start);
    /// Per candidate: the planted limbs off its path leave the floor watch (PlantedLimbs plants them).
    void markHolds(std::span<const int> path);
    /// The second stage: planted limbs off the chosen line go back to where they were held.
    /// `released`: the winner's LineState::releasedTethers (those limbs ride with the body).
    void plantHolds(const Character &character, std::span<const int> path, const Vec3 &axis, unsigned released,
                    Pose &out, std::vector<std::string> &contacts) const;
    /// A secondary leg the floor stopped folds at the knee instead of bowing (strokeholds.cpp).
    void foldFloorLegs(const Character &character, const Candidate &winner, const Pose &start,
                       Pose &out) const;
    /// A foot on the chosen line whose ankle the solve put on the floor lands flat (landFeet).
    void landFeet(const Character &character, std::span<const int> path, Pose &out) const;
    /// The pose within the joint limits, then (floor on) no foot under the floor (strokeholds.cpp).
    void keepWithinLimits(const Character &character, std::span<const int> path, Pose &out);
    Status checkStray(const Character &character, const Stroke &stroke) const;
    /// limblines.cpp: the limb lines whose first joint the stroke starts at (Auto).
    std::vector<int> limbsAtStart(const Character &character, const Stroke &stroke) const;
    const BodyLine &lineOf(const Character &character, const Candidate &c) const;
    /** How far a candidate's line lies from the stroke as posed now (fractions of its length). */
    struct ViewFit {
        double distance = 0; ///< mean over its joints, each against the stroke point at its s
        double shape = 0;    ///< the same less the mean offset, for a line of action
        double ends = 0;     ///< mean of its two end joints' distances, each capped at endPriorCap
    };
    ViewFit viewFit(const LineSetup &setup) const;
    void score(Candidate &c);
    double poseChange(const Candidate &c) const; ///< sum of the squared angles its solve turned
    void alignRoot(Candidate &c) const;
    /// Angle (radians) its solve turned the pelvis-to-head direction (0 without a humanoid map).
    double torsoTurn(const Candidate &c);
    /// Directions whose torsos turn within this of each other are a tie for chooseDirection.
    static constexpr double kTorsoTieRad = 30.0 * M_PI / 180.0;
    /// A torso turned more than this (pelvis to head, from the start) is upside down.
    static constexpr double kTurnedOverRad = 120.0 * M_PI / 180.0;
    void holdTorso(int chosen, const Character &character);
    /// SolveOptions::rescaleLongerBeyond: the winner matched again at the stroke's size (strokesize.cpp).
    void matchStrokeSize(Candidate &c, bool secondary);
    /// The winner let a planted limb go and turned the torso over: solved again holding it.
    void keepContactsUpright(int chosen);
    /// Solves `c` again from the start pose, to convergence, and scores it.
    void solveAgain(Candidate &c, bool keepTethers);
    /// Solves `c` again from the start with its line's common ancestor held; true if that keeps
    /// the torso up.
    bool heldUpright(Candidate &c);
    /// The winner turned the torso over: the best few others are converged, and the first that
    /// keeps it up with a score within the choice margin wins instead.
    int preferUpright(int chosen);
    static constexpr int kUprightTries = 4;
    int chooseDirection(int chosen, const IterationCallback &callback);

    SolveOptions mOptions;
    PoseSolver mSolver;
    PreparedStroke mPrepared;
    ArcLengthCurve mCurve;
    std::vector<RigidTransform> mWorld, mCandidateWorld;
    std::pair<int, int> mTorso{-1, -1}; ///< the humanoid's root and head joints
    std::vector<unsigned char> mPrincipal, mLocked, mFloorSkip, mLimbLocked;
    std::vector<double> mFloorHeights; ///< per joint, for LineProblem::floorHeights (findHolds)
    struct Hold {
        Limb limb;
        RigidTransform end;            ///< where the limb's end joint is held (world)
        std::vector<std::string> planted; ///< the joints that touched the floor (empty: a pin)
        bool pinned = false;           ///< the user pinned its end: it never lets go
    };
    std::vector<Hold> mHolds;
    std::vector<Limb> mFeet; ///< the humanoid's feet (findHolds), for landFeet
    /// Which rig mRigLimits and mRigGuards were made for (findHolds).
    struct LimitsKey {
        const Character *character = nullptr;
        int joints = -1;
        double height = 0;
        std::string spec;
        std::array<int, kExtremityCount + 1> humanoid{}; ///< root and extremities (an override changes them)
        bool operator==(const LimitsKey &) const = default;
    };
    LimitsKey mLimitsKey;
    JointLimits mRigLimits;
    std::vector<FootGuard> mRigGuards;
    JointLimits mLimits;     ///< the humanoid's (findHolds), when SolveOptions::jointLimits
    JointLimits mPathLimits; ///< ... of the joints on the chosen line (keepWithinLimits)
    std::vector<FootGuard> mGuards; ///< its feet on the floor after the limits (findHolds)
    std::vector<std::pair<int, Vec3>> mPins; ///< the stroke's pins (joint, world position)
    std::vector<std::pair<int, Vec3>> mHeld; ///< per candidate: the pins its line holds itself
    std::vector<LineProblem::Tether> mTethers; ///< per candidate: its planted limbs' upper joints
    std::vector<int> mPath;
    std::vector<Candidate> mCandidates;
    std::vector<int> mOrder;
};

} // namespace linea
