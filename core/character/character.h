#pragma once
// character/: the built-in mannequin and characters imported through Assimp.

#include "skeleton/bodylines.h"
#include "skeleton/mesh.h"

#include <atomic>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace linea {

/** A posable character: skeleton, skinned meshes, extremities and body lines. */
struct Character {
    std::string spec;                    ///< "builtin:mannequin" or the file path it came from
    Skeleton skeleton;
    std::vector<SkinnedMesh> meshes;
    std::optional<HumanoidMap> humanoid; ///< nullopt for non-humanoid rigs
    std::vector<BodyLine> bodyLines;     ///< ten for a humanoid, leaf-to-leaf chains otherwise
    /// Limb lines (issue 15): one limb or the spine without a maximal line; never in Auto's
    /// list of lines, chosen when a stroke starts at their first joint or by name.
    std::vector<BodyLine> limbLines;
    double height = 0;                   ///< rest-pose height in the character's units
    double restExtent = 0;               ///< the rest pose's largest side (a rig lying down: its length)
    /**
     * One of the character's units in metres, as its file says: 1 for the mannequin and glTF
     * (metres by definition), UnitScaleFactor / 100 for FBX, Collada's <unit>; 0 when the file
     * does not say (BVH, DirectX .x), so exports keep its numbers as they are.
     */
    double metresPerUnit = 0;
    /// Height added to every root joint's rest translation (and to the bind-pose mesh) so that the
    /// rest pose stands on the floor: its lowest point at y = 0 (docs/conventions.md, "World").
    /// 0 for a rig that already stands there; CMU's 01_01.bvh gets about +17 (its units).
    double floorOffset = 0;
    /// The axis-aligned turn, about the file's origin, that stood a humanoid up whose file lays it
    /// down (BCN_Epileptic.X, a Z-up 3ds Max rig: a quarter turn about X): applied to every root
    /// joint's rest rotation and translation and to the bind-pose mesh before floorOffset lifts
    /// it, so rest world = T(0, floorOffset, 0) * uprightRotation * the file's rest world.
    /// Identity for a rig that stands (its head's direction within about 45 degrees of +Y) and for
    /// a non-humanoid, whose up Linea cannot tell (docs/conventions.md, "World").
    Quat uprightRotation = Quat::Identity();

    /** A body line or a limb line by id; nullptr when the character has none. */
    const BodyLine *findBodyLine(std::string_view id) const;
};

constexpr const char *kMannequinSpec = "builtin:mannequin";

/** The built-in wooden mannequin (docs/mannequin.md): 1.75 m, Y up, facing +Z, left on +X. */
Character makeMannequin();

struct ImportOptions {
    /// Assimp runs in a child process (docs/robustness.md); past this it is stopped.
    double timeoutSeconds = 120.0;
    /// Polled while Assimp runs; set, the import stops and returns "cannot import 'FILE': cancelled".
    const std::atomic<bool> *cancel = nullptr;
};

/** Imports a rig file through Assimp (BVH, FBX, glTF/GLB, Collada, .x), in a child process. */
Expected<Character> importCharacter(const std::filesystem::path &path, const ImportOptions &options = {});
/** Imports a rig from memory; `hint` is the file extension ("fbx", "bvh", ...). */
Expected<Character> importCharacterFromMemory(const void *data, size_t size, const std::string &hint);

/**
 * Loads a character from a project's "character" spec: "builtin:mannequin", or a path,
 * absolute or relative to baseDir; then applies the humanoid override and builds body lines.
 */
Expected<Character> loadCharacter(const std::string &spec, const std::filesystem::path &baseDir,
                                  const std::map<std::string, std::string> &humanoidOverride = {},
                                  const ImportOptions &importOptions = {});

/**
 * Fills humanoid and bodyLines, stands a humanoid up that its file lays down (uprightRotation),
 * stands the character on the floor (floorOffset), then fills height and restExtent from the
 * skeleton (and meshes). Idempotent: finishing a finished character (import, then a humanoid
 * override) changes nothing; an override that makes a lying rig a humanoid stands it up.
 */
Status finishCharacter(Character &character, const std::map<std::string, std::string> &humanoidOverride = {});

} // namespace linea
