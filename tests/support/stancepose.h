#pragma once
// Test helper: a pose that moves the upper body over planted feet, as an upper-body stroke whose
// solve holds the feet gives (issue 13), and a project keying it after the rest pose.

#include "anim/contacts.h"
#include "anim/footlock.h"
#include "anim/posedata.h"
#include "project/project.h"

namespace linea::test {

/**
 * The hips shifted sideways, down and forward and turned, the spine and left arm bent, both feet
 * put back where they are in `start` (position and orientation) by two-bone IK.
 */
inline Pose shiftedStance(const Character &c, const Pose &start)
{
    const Skeleton &s = c.skeleton;
    const auto startWorld = worldTransforms(s, start);
    Pose pose = start;
    pose.root += Vec3(0.16, -0.12, 0.08) * (c.height / 1.75);
    auto turn = [](double angle, const Vec3 &axis) { return Quat(Eigen::AngleAxisd(angle, axis.normalized())); };
    const std::pair<const char *, Quat> bends[] = {{"Hips", turn(0.35, Vec3(0.2, 1, 0.3))},
                                                    {"Spine", turn(0.5, Vec3(0, 0.3, 1))},
                                                    {"LeftArm", turn(1.1, Vec3(0, 0, 1))}};
    for (const auto &[name, q] : bends)
        if (const int j = s.find(name); j >= 0)
            pose.rotations[j] = q;
    for (const Limb &limb : humanoidLimbs(c))
        if (limb.extremity == Extremity::LeftFoot || limb.extremity == Extremity::RightFoot)
            plantLimb(s, limb, startWorld[limb.end], pose);
    return pose;
}

/** Key 0 without a pose (rest) and key 24 at shiftedStance(rest), both without strokes. */
inline Project restThenStance(const Character &c, const std::string &spec)
{
    Project p;
    p.character = spec;
    p.length = 25;
    Keyframe a, b;
    a.frame = 0;
    b.frame = 24;
    b.pose = toPoseData(c.skeleton, shiftedStance(c, Pose::rest(c.skeleton)));
    p.keyframes = {a, b};
    return p;
}

} // namespace linea::test
