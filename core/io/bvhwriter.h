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
 * Writes BVH as docs/conventions.md ("BVH as we write it") defines it: root channels
 * Xposition Yposition Zposition Zrotation Xrotation Yrotation, other joints Zrotation Xrotation
 * Yrotation, degrees, R = Rz · Rx · Ry. A leaf joint that is its parent's only child becomes that
 * parent's End Site. OFFSETs are rest offsets in the parent's world-aligned frame and rest
 * rotations are folded into the channels, so the file's forward kinematics gives our world joint
 * positions at every frame for any rig. Joint names are made space-free and unique.
 * Needs a single root (joint 0) and at least one frame.
 */
Expected<std::string> writeBvhString(const Skeleton &skeleton, int frameCount, const BvhFrameSource &frames,
                                     const BvhWriteOptions &options = {});
Expected<std::string> writeBvhString(const Skeleton &skeleton, std::span<const Pose> frames,
                                     const BvhWriteOptions &options = {});

/** writeBvhString, then an atomic write to path (never a partial file). */
Status writeBvhFile(const std::filesystem::path &path, const Skeleton &skeleton, int frameCount,
                    const BvhFrameSource &frames, const BvhWriteOptions &options = {});

/** The BVH joint names writeBvhString uses for skeleton's joints: space-free and unique. */
std::vector<std::string> bvhJointNames(const Skeleton &skeleton);
/** Per joint: true when the writer writes it as its parent's End Site (no channels). */
std::vector<bool> bvhEndSites(const Skeleton &skeleton);

} // namespace linea
