#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "character/character.h"
#include "project/project.h"

#include <filesystem>

namespace linea {

/**
 * Stands `character` where `placement` says and gives it that height (Project::characterPlacement):
 * every root's rest translation and the bind-pose meshes move up by the difference of the floor
 * offsets, so skinning and the rest pose stay as they were, only higher or lower.
 */
void placeCharacter(Character &character, const CharacterPlacement &placement);

/**
 * The character a project names (its "character" spec, a path relative to `baseDir`), with the
 * project's humanoid override and placement: the one its poses were made on.
 */
Expected<Character> loadProjectCharacter(const Project &project, const std::filesystem::path &baseDir,
                                         const ImportOptions &importOptions = {});

} // namespace linea
