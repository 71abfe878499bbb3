#include "anim/projectcharacter.h"

namespace linea {

void placeCharacter(Character &character, const CharacterPlacement &placement)
{
    const double lift = placement.floorOffset - character.floorOffset;
    Skeleton &skeleton = character.skeleton;
    for (int j = 0; j < skeleton.size(); ++j)
        if (skeleton.parents[j] < 0)
            skeleton.restTranslations[j].y() += lift;
    for (SkinnedMesh &mesh : character.meshes) // the stand-in bones too: they are drawn at rest
        for (Vec3f &p : mesh.positions)
            p.y() += static_cast<float>(lift);
    character.floorOffset = placement.floorOffset;
    character.height = placement.height;
}

Expected<Character> loadProjectCharacter(const Project &project, const std::filesystem::path &baseDir,
                                         const ImportOptions &importOptions)
{
    Expected<Character> character = loadCharacter(project.character, baseDir, project.humanoid, importOptions);
    if (character && project.characterPlacement)
        placeCharacter(*character, *project.characterPlacement);
    return character;
}

} // namespace linea
