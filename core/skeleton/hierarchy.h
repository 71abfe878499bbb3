#pragma once
// skeleton/: questions about the joint hierarchy that several solvers and figures ask.

#include "skeleton/skeleton.h"

namespace linea {

/** True when `joint` is `ancestor` or hangs below it (joints are in topological order). */
inline bool isAncestorOrSelf(const Skeleton &skeleton, int ancestor, int joint)
{
    for (; joint >= 0; joint = skeleton.parents[joint])
        if (joint == ancestor)
            return true;
    return false;
}

} // namespace linea
