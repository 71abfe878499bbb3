// StrokeSolver's answer to a stroke drawn at another size than the body (issue 12: "the paper's
// warp exists for strokes that are longer or shorter than the body"). Rigid bones cannot cover a
// stroke 12 % longer or shorter than they are; the warp spreads the difference, and problem (1)
// then bends the line to reach both ends, so its shape left the stroke's. Once the chosen line has
// converged, a line whose drawn length is still off the stroke's is matched again with its
// projection scaled to the stroke's size: it takes the stroke's shape and keeps its own size.
#include "solve/bodylinechoice.h"

#include <algorithm>
#include <cmath>

namespace linea {

void StrokeSolver::matchStrokeSize(Candidate &c, bool secondary)
{
    // A limb line has two or three bones, bent at one or two corners the stroke rounds (its own
    // corner weights, limbLines): its drawn length says little about the size it was drawn at.
    if (c.limb || !(mCurve.length() > 0))
        return;
    const PoseSolver::DrawnLine converged = mSolver.drawnLine(c.setup, &c.state);
    const PoseSolver::DrawnLine start = mSolver.drawnLine(c.setup, nullptr);
    if (!(converged.length > 0) || !(start.length > 0))
        return;
    const double now = std::log(mCurve.length() / converged.length);
    const double before = std::log(mCurve.length() / start.length);
    if (!(std::abs(now) > mOptions.rescaleBeyond))
        return;
    if (now < 0 && secondary && !mOptions.rescaleShorterSecondary)
        return;
    if (now < 0 && !(-before > mOptions.rescaleShorterStartBeyond))
        return;
    // The larger of the two estimates: a first solve may have crumpled the line to fit a shorter
    // stroke (a knee or the neck folded), which shortens it as drawn and hides the difference. It
    // then starts over from the start pose: rescaled from the crumpled line, the fold stayed (a
    // mannequin's head-to-foot C drawn x0.88: 12 px off the pose that drew it, 3.5 px so).
    const bool restart = before * now > 0 && std::abs(before) > std::abs(now);
    const double logRatio = restart ? before : now;
    const double span = std::max(mOptions.rescaleNoneBeyond - mOptions.rescaleFullUpTo, 1e-9);
    const double share = std::clamp((mOptions.rescaleNoneBeyond - std::abs(logRatio)) / span, 0.0, 1.0);
    if (!(share > 0))
        return;
    // About the mean of the converged line's drawn vertices: the body stays centred where the
    // first match put it. About the stroke's arc-length midpoint instead, a x0.88 hand-to-foot
    // stroke on CMU 01_01 landed 15 px off the pose that drew it (joints cluster at hips and hands).
    c.setup.lineScale = std::exp(share * logRatio);
    c.setup.lineCentre = converged.centre;
    if (restart) {
        const int done = c.state.iterations;
        mSolver.start(c.setup, c.state);
        alignRoot(c);
        c.state.iterations = done;
    }
    mSolver.reconverge(c.setup, c.state);
}

} // namespace linea
