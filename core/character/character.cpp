// Character loading by spec, and the derived data every character carries (extremities, lines, height).
#include "character/character.h"

#include "character/bonemesh.h"
#include "character/upright.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace linea {

const BodyLine *Character::findBodyLine(std::string_view id) const
{
    for (const BodyLine &line : bodyLines)
        if (line.id == id)
            return &line;
    for (const BodyLine &line : limbLines)
        if (line.id == id)
            return &line;
    return nullptr;
}

namespace {

/** The rest pose's bounding box: joints and bind-pose vertices alike. */
Eigen::AlignedBox3d restBox(const Character &character)
{
    Eigen::AlignedBox3d box;
    for (const Vec3 &p : worldPositions(character.skeleton, Pose::rest(character.skeleton)))
        box.extend(p);
    for (const SkinnedMesh &mesh : character.meshes)
        for (const Vec3f &p : mesh.positions)
            box.extend(p.cast<double>());
    return box;
}

/**
 * The rest pose's lowest point: its mesh's lowest bind-pose vertex, or its lowest joint (end
 * sites are joints) when it has no surface of its own. Nullopt for a character with neither.
 */
std::optional<double> restLowestPoint(const Character &character)
{
    std::optional<double> lowest;
    auto lower = [&](double y) { lowest = lowest ? std::min(*lowest, y) : y; };
    for (const SkinnedMesh &mesh : character.meshes)
        if (!mesh.standIn)
            for (const Vec3f &p : mesh.positions)
                lower(p.y());
    if (lowest)
        return lowest;
    for (const Vec3 &p : worldPositions(character.skeleton, Pose::rest(character.skeleton)))
        lower(p.y());
    return lowest;
}

/**
 * Raises (or lowers) the rest pose so that its lowest point is at y = 0: every root's rest
 * translation and the bind-pose vertices move by the same height, so skinning
 * (world_pose * world_rest^-1) deforms the mesh as before.
 */
void standOnFloor(Character &character)
{
    const std::optional<double> lowest = restLowestPoint(character);
    if (!lowest || !std::isfinite(*lowest))
        return;
    const double offset = -*lowest;
    // A second finish measures the rounding of the first (1e-16 of the size): leave it.
    const double size = std::max({1.0, std::abs(*lowest), restBox(character).sizes().maxCoeff()});
    if (std::abs(offset) <= 1e-9 * size)
        return;
    Skeleton &skeleton = character.skeleton;
    for (int j = 0; j < skeleton.size(); ++j)
        if (skeleton.parents[j] < 0)
            skeleton.restTranslations[j].y() += offset;
    for (SkinnedMesh &mesh : character.meshes)
        for (Vec3f &p : mesh.positions)
            p.y() += static_cast<float>(offset);
    character.floorOffset += offset;
}

} // namespace

Status finishCharacter(Character &character, const std::map<std::string, std::string> &humanoidOverride)
{
    const Skeleton &skeleton = character.skeleton;
    if (Status valid = skeleton.validate(); !valid)
        return makeError(character.spec + ": " + valid.message());
    character.humanoid = findHumanoid(skeleton);
    if (!humanoidOverride.empty()) {
        Expected<HumanoidMap> map = applyHumanoidOverride(skeleton, character.humanoid, humanoidOverride);
        if (!map)
            return makeError(character.spec + ": " + map.message());
        character.humanoid = *map;
    }
    character.bodyLines =
        character.humanoid ? humanoidBodyLines(skeleton, *character.humanoid) : leafBodyLines(skeleton);
    if (character.bodyLines.empty())
        return makeError(character.spec + ": the skeleton has no bones to pose (a single joint)");
    character.limbLines =
        character.humanoid ? humanoidLimbLines(skeleton, *character.humanoid) : leafLimbLines(skeleton);
    std::erase_if(character.meshes, [](const SkinnedMesh &mesh) { return mesh.standIn; });
    standUpright(character);
    standOnFloor(character);
    const Eigen::AlignedBox3d box = restBox(character);
    character.height = box.isEmpty() ? 0.0 : box.sizes().y();
    character.restExtent = box.isEmpty() ? 0.0 : box.sizes().maxCoeff();
    if (character.meshes.empty()) { // a BVH rig: give it a visible, exportable surface
        character.meshes.push_back(boneDisplayMesh(skeleton, character.height));
        character.meshes.back().standIn = true;
    }
    return {};
}

Expected<Character> loadCharacter(const std::string &spec, const std::filesystem::path &baseDir,
                                  const std::map<std::string, std::string> &humanoidOverride,
                                  const ImportOptions &importOptions)
{
    Character character;
    if (spec == kMannequinSpec) {
        character = makeMannequin();
    } else if (spec.rfind("builtin:", 0) == 0) {
        return makeError("unknown built-in character '" + spec + "' (the built-in one is " + kMannequinSpec +
                         ")");
    } else if (spec.empty()) {
        return makeError("the character spec is empty; give builtin:mannequin or a rig file");
    } else {
        const std::filesystem::path path(spec);
        Expected<Character> imported = importCharacter(path.is_absolute() ? path : baseDir / path, importOptions);
        if (!imported)
            return imported.error();
        character = std::move(imported.value());
    }
    character.spec = spec;
    if (Status finished = finishCharacter(character, humanoidOverride); !finished)
        return finished.error();
    return character;
}

} // namespace linea
