#pragma once
// export/: turning a project into an animation file: formats, units and presets, sampling.

#include "character/character.h"
#include "util/expected.h"

#include <optional>
#include <string>
#include <string_view>

namespace linea {

enum class ExportFormat { Bvh, Fbx, Glb };

/** The file extension of a format, without the dot: "bvh", "fbx", "glb". */
const char *exportExtension(ExportFormat format);
/** The format a file name's extension names (case-insensitive), or nullopt. */
std::optional<ExportFormat> exportFormatForPath(std::string_view path);

/** The unit of the numbers in an exported file (`linea-cli export --units`). */
enum class ExportUnits {
    Default,     ///< centimetres for BVH and FBX (Maya, MotionBuilder), metres for glTF; rig's own when unknown
    Metres,      ///< "m"
    Centimetres, ///< "cm"
    Source,      ///< "source": the rig's numbers as they are
};

/** "m", "cm", "source" (and "default"). */
const char *unitsName(ExportUnits units);
std::optional<ExportUnits> parseUnits(std::string_view text);

/** What the numbers in a file mean: the rig's units times `scale`. */
struct FileUnits {
    double scale = 1;         ///< file units per character unit
    double metresPerUnit = 0; ///< one file unit in metres; 0 when unknown (the rig's own, unsaid unit)
};

/**
 * The file units an export writes: Default resolves per format; a rig whose file does not say
 * its unit (Character::metresPerUnit = 0, a BVH rig) keeps its own numbers by default, and asking
 * it for metres or centimetres is an error that says so. glTF is metres by definition, so
 * centimetres are refused for .glb.
 */
Expected<FileUnits> resolveUnits(const Character &character, ExportFormat format, ExportUnits units);

/** The export dialog's named presets (docs/export.md): the same BVH layout, in these units. */
enum class ExportPreset {
    MayaMotionBuilder, ///< centimetres (Default): what Maya and MotionBuilder expect
    Blender,           ///< metres, Blender's unit (the rig's own when its unit is unknown)
    KeepRigUnits,      ///< the rig's numbers as they are (Source)
};

/** The units a preset asks of a rig: never an error (unknown units fall back to the rig's own). */
ExportUnits presetUnits(ExportPreset preset, const Character &character);
/** "maya", "blender", "source": the preset's key in settings. */
const char *presetKey(ExportPreset preset);
std::optional<ExportPreset> presetFromKey(std::string_view key);

/** "1 unit = 1 cm", "1 unit = 1 m", "1 unit = 2.54 cm"; unknown: "1 unit = 1 unit of the rig". */
std::string describeFileUnit(const FileUnits &units);

/** The character with every length (skeleton, meshes, height) times `scale`. */
Character scaledCharacter(const Character &character, double scale);
Skeleton scaledSkeleton(const Skeleton &skeleton, double scale);

} // namespace linea
