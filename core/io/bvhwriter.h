#pragma once
// io/: file formats and the file-system primitives they share (atomic replacement of a file).

#include "skeleton/skeleton.h"
#include "util/expected.h"

#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace linea {

/** Options of a BVH export. */
struct BvhWriteOptions {
    double fps = 24; ///< Frame Time = 1 / fps
    /**
     * Called every few hundred frames and at the end with (frames done, frame count); returning
     * false cancels the export with the Error "export cancelled" and nothing is written.
     */
    std::function<bool(int done, int total)> progress;
};

/** Fills `out` (one entry per joint, already sized) with the pose of frame `index`. */
using BvhFrameSource = std::function<void(int index, Pose &out)>;

/**
 * Writes BVH as docs/conventions.md ("BVH as we write it") defines it, the layout that Maya import
 * scripts, MotionBuilder, Blender and three.js read alike: the root with OFFSET 0 0 0 and channels
 * Xposition Yposition Zposition Zrotation Yrotation Xrotation holding its world position, every
 * other joint Zrotation Yrotation Xrotation, degrees, R = Rz · Ry · Rx. A leaf joint that is its
 * parent's only child becomes that parent's End Site. OFFSETs are rest offsets in the parent's
 * world-aligned frame and rest rotations are folded into the channels, so the file's forward
 * kinematics gives our world joint positions at every frame for any rig. Numbers are in the
 * skeleton's units (scale the skeleton and poses first for another unit). Joint names are
 * bvhJointNames'. Needs a single root (joint 0) and at least one frame.
 */
Expected<std::string> writeBvhString(const Skeleton &skeleton, int frameCount, const BvhFrameSource &frames,
                                     const BvhWriteOptions &options = {});
Expected<std::string> writeBvhString(const Skeleton &skeleton, std::span<const Pose> frames,
                                     const BvhWriteOptions &options = {});

/** writeBvhString, then an atomic write to path (never a partial file). */
Status writeBvhFile(const std::filesystem::path &path, const Skeleton &skeleton, int frameCount,
                    const BvhFrameSource &frames, const BvhWriteOptions &options = {});

/**
 * The BVH joint names writeBvhString uses for skeleton's joints: letters, digits and '_' only
 * (any other character becomes '_', "mixamorig:Hips" -> "mixamorig_Hips"), never starting with
 * a digit, unique ("_2", "_3" for repeats): what Maya accepts as a joint name.
 */
std::vector<std::string> bvhJointNames(const Skeleton &skeleton);
/** Per joint: true when the writer writes it as its parent's End Site (no channels). */
std::vector<bool> bvhEndSites(const Skeleton &skeleton);

} // namespace linea
