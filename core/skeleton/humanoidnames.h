#pragma once
// skeleton/: joint names as humanoid detection (humanoid.cpp) and mirroring (mirrormap.cpp) read them.

#include "skeleton/humanoid.h"

#include <string_view>
#include <vector>

namespace linea {

/** A word of a joint name, [begin, end) in it. */
struct NameWord {
    size_t begin, end;
};

/**
 * The words of a joint name, split at separators, camel case and digit edges:
 * "mixamorig:LeftHandIndex1" gives mixamorig, Left, Hand, Index, 1; "Bip01 L Thigh" gives Bip, 01, L, Thigh.
 */
std::vector<NameWord> nameWords(std::string_view name);

/** The root and extremities the joint names give; slots the names do not fill stay -1. */
HumanoidMap humanoidMapFromNames(const Skeleton &skeleton);

} // namespace linea
