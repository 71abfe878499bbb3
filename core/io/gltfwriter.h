#pragma once

#include "io/fbxwriter.h"

namespace linea {

/** What a glTF export writes: the same as an FBX export (a character and one pose a frame). */
using GltfExportInput = FbxExportInput;

/**
 * Writes binary glTF 2.0 (.glb) through Assimp's exporter: the joint nodes at rest, the skinned
 * meshes with their skin, and one animation with a key per frame (times in seconds).
 */
Status writeGlb(const GltfExportInput &input, const std::filesystem::path &path,
                const ExportProgressFn &progress = {});

} // namespace linea
