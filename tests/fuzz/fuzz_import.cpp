// libFuzzer target: character import through Assimp, from memory. The first byte picks the format
// hint so one corpus covers BVH, FBX, glTF, Collada, DirectX .x and OBJ
// (seeds in corpus/import/ start with that byte: 00 bvh, 01 fbx, 02 gltf, 03 glb, 04 dae, 05 x, 06 obj).
#include "character/character.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, size_t size)
{
    static const char *const kHints[] = {"bvh", "fbx", "gltf", "glb", "dae", "x", "obj"};
    if (size < 1)
        return 0;
    const char *hint = kHints[data[0] % (sizeof(kHints) / sizeof(kHints[0]))];
    const auto character = linea::importCharacterFromMemory(data + 1, size - 1, hint);
    if (!character) {
        if (character.message().empty())
            std::abort();
        return 0;
    }
    if (!character->skeleton.validate())
        std::abort();
    for (const auto &mesh : character->meshes)
        for (const auto &joints : mesh.joints)
            for (int j : joints)
                if (j < 0 || j >= character->skeleton.size())
                    std::abort();
    return 0;
}
