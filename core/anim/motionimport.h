#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "io/bvhreader.h"
#include "project/project.h"
#include "skeleton/skeleton.h"

#include <filesystem>
#include <vector>

namespace linea {

/** How a motion clip becomes keyframes. */
struct MotionImportOptions {
    int every = 1;          ///< keep clip frames 0, N, 2N, ... (N >= 1)
    int firstClipFrame = 0; ///< first clip frame to keep
    int lastClipFrame = -1; ///< last clip frame to consider; -1 for the clip's end
    int firstKeyframe = 0;  ///< project frame of the first key; the others follow one frame apart
    Interpolation interpolation = Interpolation::Smooth;
    /**
     * Character units per clip unit, for the root's positions; 0 finds it from the rigs' bone
     * lengths (clipUnitScale), so a clip Linea wrote in centimetres lands right on a rig in metres.
     */
    double clipScale = 0;
};

/** The keyframes made from a clip, with the timing that plays them at the clip's speed. */
struct ImportedMotion {
    std::vector<Keyframe> keyframes; ///< each with `pose` set and no strokes
    double fps = 24;                 ///< clip fps / every: plays the keys at the clip's speed
    int matchedJoints = 0;           ///< character joints that the clip drives (by name)
    double clipScale = 1;            ///< character units per clip unit the root positions took
    Quat turn = Quat::Identity();    ///< clip axes to the character's (clipTurn); identity for most
};

/**
 * For each character joint, the clip joint of the same name, or of the name Linea's BVH export
 * gives it (bvhJointNames: "mixamorig:Hips" is "mixamorig_Hips" in the file); -1 when none.
 */
std::vector<int> matchClipJoints(const Skeleton &character, const BvhClip &clip);

/**
 * Character units per clip unit, from the lengths of the bones both have: 1 when they are within
 * a factor of 2 (same units, other proportions), else the ratio, snapped to a power of ten, to
 * inches or feet per metre (or back) when within 2 % of one (a clip in cm on a rig in m: 0.01).
 */
double clipUnitScale(const Skeleton &character, const BvhClip &clip, const std::vector<int> &clipJointOf);

/**
 * The rotation from the clip's axes to the character's: the one of the 24 axis-aligned turns that
 * best takes the clip's rest bones (those both rigs have) onto the character's, when it beats
 * identity by a quarter of the bones' length; identity otherwise. A clip recorded in the axes of a
 * humanoid's file that Linea stood up (Character::uprightRotation, a Z-up BCN_Epileptic.X) gets
 * that turn, so it plays upright; a clip Linea wrote for the standing rig gets identity.
 */
Quat clipTurn(const Skeleton &character, const BvhClip &clip, const std::vector<int> &clipJointOf);

/**
 * Retargets a clip's frames onto a character skeleton by joint name and returns them as
 * keyframes. Each matched joint takes the clip joint's change of world orientation from its
 * rest, so rigs with other rest rotations (an FBX export of the same skeleton) get the same
 * motion; joints the clip does not have stay at rest. The root takes the clip root's position,
 * in the character's units (MotionImportOptions::clipScale). Rotations and positions are turned
 * into the character's axes first (clipTurn, ImportedMotion::turn).
 * For the clip's own skeleton this reproduces the clip's forward kinematics exactly.
 */
Expected<ImportedMotion> motionToKeyframes(const Skeleton &character, const BvhClip &clip,
                                           const MotionImportOptions &options = {});

/** Reads a BVH file (io/bvhreader.h) and converts it with motionToKeyframes. */
Expected<ImportedMotion> importBvhMotion(const Skeleton &character, const std::filesystem::path &path,
                                         const MotionImportOptions &options = {});

/**
 * The pose of one clip frame on the character (what motionToKeyframes stores per key); `turn`
 * takes the clip's axes to the character's (clipTurn).
 */
Pose retargetPose(const Skeleton &character, const BvhClip &clip, const std::vector<int> &clipJointOf,
                  const Pose &clipPose, double clipScale = 1.0, const Quat &turn = Quat::Identity());

} // namespace linea
