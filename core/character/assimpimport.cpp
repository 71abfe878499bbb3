// Rig files through Assimp: BVH, FBX, glTF/GLB, Collada, DirectX .x. Units and axes stay the file's.
#include "character/assimpscene.h"
#include "character/character.h"
#include "character/characterwire.h"
#include "character/importprocess.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>

#include <cctype>
#include <cmath>
#include <exception>

namespace linea {

namespace {

// No step that renames, merges or drops nodes or bones (OptimizeGraph, Debone, PreTransformVertices).
constexpr unsigned kPostProcess = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_GenSmoothNormals | aiProcess_LimitBoneWeights |
                                  aiProcess_SortByPType;

void configure(Assimp::Importer &importer)
{
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false); // no $AssimpFbx$ pivot nodes
    importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);   // no stick-figure mesh for BVH
    importer.SetPropertyBool(AI_CONFIG_IMPORT_REMOVE_EMPTY_BONES, false);  // weightless bones are joints too
    importer.SetPropertyInteger(AI_CONFIG_PP_LBW_MAX_WEIGHTS, 4);
}

/** Assimp's messages can span lines; a user-facing error is one line. */
std::string oneLine(std::string text)
{
    for (char &c : text)
        if (c == '\n' || c == '\r')
            c = ' ';
    while (!text.empty() && text.back() == ' ')
        text.pop_back();
    return text.empty() ? "unknown Assimp error" : text;
}

std::string lowerExtension(const std::string &name)
{
    std::string ext = std::filesystem::path(name).extension().string();
    for (char &c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

/**
 * What one unit of the imported rig is in metres (Character::metresPerUnit). Assimp keeps FBX
 * numbers as the file has them and records its UnitScaleFactor (centimetres per unit; FBX's
 * default is 1), scales Collada scenes to metres by their <unit>, and glTF is in metres by
 * definition. BVH and .x say nothing: 0.
 */
double metresPerUnit(const aiScene &scene, const std::string &name)
{
    const std::string ext = lowerExtension(name);
    if (ext == ".fbx") {
        double factor = 1.0;
        float single = 0;
        if (scene.mMetaData && !scene.mMetaData->Get("UnitScaleFactor", factor) &&
            scene.mMetaData->Get("UnitScaleFactor", single))
            factor = single;
        return factor > 0 && std::isfinite(factor) ? factor / 100.0 : 0.01;
    }
    if (ext == ".gltf" || ext == ".glb" || ext == ".dae" || ext == ".zae")
        return 1.0;
    return 0.0;
}

/** The rig as the file has it; `finish` derives the humanoid map, body lines and height too. */
Expected<Character> characterFromScene(const aiScene *scene, const std::string &name,
                                       const std::string &error, bool finish)
{
    if (!scene || !scene->mRootNode)
        return makeError("cannot import '" + name + "': " + oneLine(error));
    Expected<SceneSkeleton> skeleton = sceneSkeleton(*scene, name);
    if (!skeleton)
        return skeleton.error();
    Character character;
    character.spec = name;
    character.metresPerUnit = metresPerUnit(*scene, name);
    character.meshes = sceneMeshes(*scene, *skeleton);
    character.skeleton = std::move(skeleton->skeleton);
    if (finish)
        if (Status finished = finishCharacter(character); !finished)
            return finished.error();
    return character;
}

} // namespace

std::string importRigForPipe(const std::filesystem::path &path)
{
    try {
        Assimp::Importer importer;
        configure(importer);
        const aiScene *scene = importer.ReadFile(path.string(), kPostProcess);
        return encodeImportResult(characterFromScene(scene, path.string(), importer.GetErrorString(), false));
    } catch (const std::exception &e) { // Assimp should not throw out of ReadFile; never let it cross core
        return encodeImportResult(makeError("cannot import '" + path.string() + "': " + oneLine(e.what())));
    }
}

Expected<Character> importCharacterFromMemory(const void *data, size_t size, const std::string &hint)
{
    const std::string name = "<memory>." + hint;
    if (!data || size == 0)
        return makeError("cannot import '" + name + "': no data");
    try {
        Assimp::Importer importer;
        configure(importer);
        const aiScene *scene = importer.ReadFileFromMemory(data, size, kPostProcess, hint.c_str());
        return characterFromScene(scene, name, importer.GetErrorString(), true);
    } catch (const std::exception &e) {
        return makeError("cannot import '" + name + "': " + oneLine(e.what()));
    }
}

} // namespace linea
