#pragma once

#include "character/character.h"
#include "skeleton/skeleton.h"

#include <filesystem>
#include <functional>
#include <span>
#include <string>

namespace linea {

/** Called with the fraction done (0..1); return false to cancel the export. */
using ExportProgressFn = std::function<bool(double fraction)>;

/** What a binary FBX export writes: a character and one pose per exported frame. */
struct FbxExportInput {
    const Character *character = nullptr;
    std::span<const Pose> frames; ///< frames[i] is scene frame firstFrame + i
    double fps = 24;
    int firstFrame = 0;
    std::string takeName = "Take 001";
    /**
     * One unit of the character's numbers in metres; GlobalSettings' UnitScaleFactor (centimetres
     * per unit) is 100 times this. 0 (unknown: a BVH rig) writes 100, the metres Blender reads a
     * BVH unit as.
     */
    double metresPerUnit = 1;
};

/**
 * Builds a binary FBX 7.4 file in memory (docs/export.md): LimbNode skeleton at rest, skinned
 * meshes with a Skin deformer, clusters and a bind pose, one animation stack of per-frame keys.
 * Numbers are the character's, their unit in UnitScaleFactor (FbxExportInput::metresPerUnit),
 * Y up, facing +Z.
 */
Expected<std::string> buildFbx(const FbxExportInput &input, const ExportProgressFn &progress = {});

/** buildFbx, then an atomic write: the target is replaced only when everything succeeded. */
Status writeFbx(const FbxExportInput &input, const std::filesystem::path &path,
                const ExportProgressFn &progress = {});

} // namespace linea
