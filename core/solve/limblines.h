#pragma once
// solve/: limb lines (paper §7, issue 15): posing one limb or the spine without a maximal line.

#include "skeleton/skeleton.h"

#include <span>
#include <vector>

namespace linea {

/**
 * Per joint, 1 for every joint a limb line must not move: all but the limb's first joint
 * (`joints`, first joint first) and what hangs below it, and below the first joint the children
 * off the limb (the legs under the spine line's hips), so that the first joint does not turn
 * when it carries them (PoseSolver: a joint turns only if nothing locked hangs below it).
 */
void limbLocks(const Skeleton &skeleton, std::span<const int> joints, std::vector<unsigned char> &locked);

} // namespace linea
