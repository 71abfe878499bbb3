#pragma once
// io/: file formats and the file-system primitives they share (atomic replacement of a file).

#include "skeleton/skeleton.h"
#include "util/expected.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace linea {

/** A BVH motion clip: its hierarchy as a Skeleton and one Pose per frame. */
struct BvhClip {
    /**
     * Joints in the file's order (depth first). Every End Site becomes a leaf joint named
     * `EndSite_<Parent>` at its OFFSET, as Assimp (and so importCharacter) names it. Rest
     * rotations are identity: a BVH rig's rest pose is its hierarchy with every channel at zero
     * (docs/conventions.md).
     */
    Skeleton skeleton;
    std::vector<bool> endSite;         ///< per joint: true for joints made from End Sites
    std::vector<Pose> frames;          ///< root = the root's position channels; rotations from the channels
    double frameTime = 0;              ///< seconds per frame, as written in the file
    std::vector<std::string> warnings; ///< things read but not representable (non-root position channels)

    double fps() const { return frameTime > 0 ? 1.0 / frameTime : 0.0; }
};

/** Prefix of the joints made from End Sites: "EndSite_LeftHand". */
constexpr const char *kBvhEndSitePrefix = "EndSite_";

/**
 * Parses BVH text: HIERARCHY (ROOT / JOINT / End Site, OFFSET, CHANNELS of any count and order)
 * and MOTION (Frames, Frame Time, data). A joint's rotation is the product of its rotation
 * channels in the order listed, in degrees. Errors name the line ("line 12: expected '{' ...").
 */
Expected<BvhClip> parseBvh(std::string_view text);
/** Reads and parses a BVH file. */
Expected<BvhClip> readBvh(const std::filesystem::path &path);

} // namespace linea
