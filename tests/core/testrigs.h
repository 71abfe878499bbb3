#pragma once
// Rigs from Debian's assimp-testmodels for the accuracy tests (solver, secondary strokes).

#include "character/character.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace linea::test {

/** An assimp-testmodels rig by its path under models/, as a humanoid; nullopt when not installed. */
inline std::optional<Character> loadRig(const std::string &relative,
                                        const std::map<std::string, std::string> &extremities = {})
{
    const std::string path = std::string(LINEA_ASSIMP_MODELS) + "/" + relative;
    if (!std::filesystem::exists(path))
        return std::nullopt;
    auto c = importCharacter(path);
    REQUIRE(c.ok());
    if (!extremities.empty())
        REQUIRE(finishCharacter(*c, extremities).ok());
    REQUIRE(c->humanoid);
    return std::move(c.value());
}

// Nobody tuned the solver on BCN_Epileptic.X; Linea does not find its extremities by itself (the
// head is a neck root, the feet have no end sites), so they are given as a project's "humanoid" would.
inline const std::map<std::string, std::string> kEpilepticExtremities = {
    {"root", "B_LowerPelvis"},       {"head", "B_Root_Neck_H"},      {"left_hand", "B_Hand_Left"},
    {"right_hand", "B_Hand_Right"}, {"left_foot", "B_Ankle_Left"}, {"right_foot", "B_Ankle_Right"}};

} // namespace linea::test
