#pragma once
// solve/: the line-of-action solver: correspondence (§3), pose problem (1), body-line choice (§4)
// and the replay of a keyframe's stroke history.

#include "project/project.h"
#include "solve/bodylinechoice.h"

#include <functional>

namespace linea {

/** Progress of a replay: one call per solver iteration, and one when a stroke is done. */
struct SolveProgress {
    int keyframe = 0;  ///< index in project.keyframes
    int frame = 0;
    int stroke = 0;    ///< index in the keyframe's strokes
    int iteration = 0; ///< solver iteration (1-based); 0 on the "stroke done" call
    double energy = 0; ///< energy (1) after that iteration, or the stroke's final energy
    const StrokeSolveSummary *done = nullptr; ///< set on the "stroke done" call
};
using ProgressFn = std::function<void(const SolveProgress &)>;

/**
 * Replays every keyframe's stroke history in order. The first stroke of a keyframe starts from
 * its base_pose when it has one, else from the previous keyframe's final pose, else from rest;
 * each later stroke starts from the pose the previous one left. Writes every stroke's `result`,
 * and each keyframe's base_pose (when missing), pose and contacts. Each stroke is solved with the
 * pins it records (Stroke::pins) and the project's floor option over `options`. A keyframe without strokes keeps its
 * pose, or gets its starting pose. Errors name the keyframe and stroke ("keyframes[1].strokes[0]:
 * stroke has 1 point; draw a longer line"); the project is then partly updated.
 */
Status solveKeyframes(Project &project, const Character &character, const SolveOptions &options = {},
                      const ProgressFn &progress = {});

/**
 * Replays the strokes of keyframe `index` alone, by the same rule, with the caller's solver (its
 * workspaces are reused). Writes results, base_pose and pose; partly updated on error.
 */
Status solveKeyframe(Project &project, const Character &character, int index, StrokeSolver &solver,
                     const ProgressFn &progress = {});

/** `base` with the project's own solve options (Project::floor): what every solve of it uses. */
SolveOptions projectSolveOptions(const Project &project, SolveOptions base = {});
/**
 * Makes `solver` solve by the project's options (a new solver, same other options, when
 * Project::floor differs from its own): callers that keep one solver across edits call it first.
 */
void followProject(StrokeSolver &solver, const Project &project);

/**
 * The joints planted in a solved pose (Keyframe::contacts, for the foot lock): the feet and hands
 * on the floor (plantedContacts) and the joints the solve planted (StrokeResult::contacts), each
 * with its world position in `pose`.
 */
std::vector<JointPin> solvedContacts(const Character &character, const Pose &pose,
                                     const std::vector<std::string> &planted = {});

/** Where keyframe `index` starts: its base_pose, else the previous keyframe's final pose, else rest. */
Pose keyframeStartPose(const Project &project, const Skeleton &skeleton, int index);
/** The keyframe's final pose: its pose, else where it starts. */
Pose keyframeFinalPose(const Project &project, const Skeleton &skeleton, int index);

/**
 * Solves the keyframes that have strokes but no pose by replaying the stroke history; keyframes
 * that already have a pose keep it exactly as saved.
 */
Status solveMissingPoses(Project &project, const Character &character);

} // namespace linea
