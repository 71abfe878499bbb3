#pragma once

#include "skeleton/skeleton.h"

#include <array>
#include <map>
#include <optional>
#include <string>

namespace linea {

/** The paper's five extremities, in the order of docs/conventions.md. */
enum class Extremity { Head = 0, LeftHand, RightHand, LeftFoot, RightFoot };
constexpr int kExtremityCount = 5;

/** "head", "left_hand", "right_hand", "left_foot", "right_foot". */
const char *extremityId(Extremity e);
std::optional<Extremity> extremityFromId(std::string_view id);

/** Which joints are the root and the five extremities of a humanoid rig. */
struct HumanoidMap {
    int root = -1;
    std::array<int, kExtremityCount> extremities{-1, -1, -1, -1, -1};

    int joint(Extremity e) const { return extremities[static_cast<int>(e)]; }
    bool complete() const;
};

/**
 * Finds the extremities by joint names (CMU/MotionBuilder, Mixamo "mixamorig:", Biped
 * "Bip01 L Hand", "hand.L"/"hand_l", "B_Hand_Left", ...), then by topology for what names miss.
 * Returns nullopt when the rig is not a humanoid (no five-extremity structure).
 */
std::optional<HumanoidMap> findHumanoid(const Skeleton &skeleton);

/**
 * Applies a project's "humanoid" override: keys "root", "head", "left_hand", ...; values joint
 * names. Unknown keys or joints give an error naming them.
 */
Expected<HumanoidMap> applyHumanoidOverride(const Skeleton &skeleton, std::optional<HumanoidMap> found,
                                            const std::map<std::string, std::string> &override_);

} // namespace linea
