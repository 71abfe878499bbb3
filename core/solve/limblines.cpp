// StrokeSolver's limb lines (issue 15, paper §7): "left_arm", "spine", ... pose one chain from an
// interior joint out to a leaf. Chosen by name, or by Auto when the stroke starts at the chain's
// first joint: nobody starts a line of action at a shoulder, every maximal line starts at a tip.
#include "solve/limblines.h"

#include "solve/bodylinechoice.h"

#include <limits>

namespace linea {

void limbLocks(const Skeleton &sk, std::span<const int> joints, std::vector<unsigned char> &locked)
{
    locked.assign(sk.size(), 1);
    if (joints.empty())
        return;
    const int first = joints.front(), next = joints.size() > 1 ? joints[1] : -1;
    // Joints are stored parents first (Skeleton::validate): one pass marks the subtree.
    for (int j = 0; j < sk.size(); ++j) {
        const int p = sk.parents[j];
        if (j == first)
            locked[j] = 0;
        else if (p >= 0 && !locked[p] && (p != first || j == next))
            locked[j] = 0;
    }
}

namespace {

/** The limb's length in the viewing plane (what rotations about the view axis can show of it). */
double limbInPlaneLength(const std::vector<RigidTransform> &world, const std::vector<int> &joints, const Vec3 &axis)
{
    double length = 0;
    for (size_t k = 0; k + 1 < joints.size(); ++k) {
        const Vec3 d = world[joints[k + 1]].translation - world[joints[k]].translation;
        length += (d - d.dot(axis) * axis).norm();
    }
    return length;
}

} // namespace

const BodyLine &StrokeSolver::lineOf(const Character &character, const Candidate &c) const
{
    return c.limb ? character.limbLines[c.line] : character.bodyLines[c.line];
}

std::vector<int> StrokeSolver::limbsAtStart(const Character &character, const Stroke &stroke) const
{
    std::vector<int> found;
    if (character.limbLines.empty() || !(mOptions.limbStartRadius > 0) || !(mCurve.length() > 0))
        return found;
    const Projector projector(stroke.camera, stroke.viewport);
    const Vec2 start = mCurve.position(0);
    auto distance = [&](int joint) { return (projector.project(mWorld[joint].translation) - start).norm(); };
    double nearestEnd = std::numeric_limits<double>::infinity();
    for (const BodyLine &line : character.bodyLines)
        if (!line.joints.empty())
            nearestEnd = std::min({nearestEnd, distance(line.joints.front()), distance(line.joints.back())});
    for (size_t i = 0; i < character.limbLines.size(); ++i) {
        const int first = character.limbLines[i].joints.front();
        const double z = (mWorld[first].translation - projector.eye).dot(projector.frame.forward);
        if (z <= Projector::kMinDepth)
            continue;
        const double radius =
            std::max(mOptions.limbStartPixels, mOptions.limbStartRadius * character.height * projector.sy / z);
        const double d = distance(first);
        if (!(d <= radius && d < nearestEnd))
            continue;
        // A stroke much longer than the limb is a line of action that happens to start there (a
        // hand-to-hand line from the side, its hand over the hip).
        double limbPixels = 0;
        const std::vector<int> &joints = character.limbLines[i].joints;
        for (size_t k = 0; k + 1 < joints.size(); ++k)
            limbPixels += (projector.project(mWorld[joints[k + 1]].translation) -
                           projector.project(mWorld[joints[k]].translation))
                              .norm();
        const double inPlane = limbInPlaneLength(mWorld, joints, viewingPlaneAxis(stroke.camera)) * projector.sy / z;
        if (mCurve.length() <= mOptions.limbLengthRatio * std::max(limbPixels, inPlane))
            found.push_back(static_cast<int>(i));
    }
    return found;
}

} // namespace linea
