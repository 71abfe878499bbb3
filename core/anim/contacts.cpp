#include "anim/contacts.h"

#include <algorithm>

namespace linea {

namespace {

constexpr Extremity kLimbExtremities[] = {Extremity::LeftFoot, Extremity::RightFoot, Extremity::LeftHand,
                                          Extremity::RightHand};

bool isFoot(Extremity e)
{
    return e == Extremity::LeftFoot || e == Extremity::RightFoot;
}

} // namespace

std::vector<Limb> humanoidLimbs(const Character &character)
{
    std::vector<Limb> limbs;
    if (!character.humanoid)
        return limbs;
    const Skeleton &s = character.skeleton;
    for (Extremity e : kLimbExtremities) {
        Limb limb;
        limb.extremity = e;
        limb.end = character.humanoid->joint(e);
        if (limb.end <= 0 || limb.end >= s.size())
            continue;
        limb.middle = s.parents[limb.end];
        limb.upper = limb.middle >= 0 ? s.parents[limb.middle] : -1;
        if (limb.upper < 0 || s.restTranslations[limb.end].norm() == 0 ||
            s.restTranslations[limb.middle].norm() == 0)
            continue;
        // Joints are in topological order: the descendants of `end` follow it.
        std::vector<bool> below(s.size(), false);
        below[limb.end] = true;
        limb.joints.push_back(limb.end);
        for (int j = limb.end + 1; j < s.size(); ++j)
            if (s.parents[j] >= 0 && below[s.parents[j]]) {
                below[j] = true;
                limb.joints.push_back(j);
            }
        limbs.push_back(std::move(limb));
    }
    return limbs;
}

std::vector<double> footStandingHeights(const Character &character)
{
    const Skeleton &s = character.skeleton;
    std::vector<double> heights(s.size(), 0.0);
    const std::vector<Limb> limbs = humanoidLimbs(character);
    if (limbs.empty())
        return heights;
    const std::vector<Vec3> rest = worldPositions(s, Pose::rest(s));
    for (const Limb &limb : limbs)
        if (isFoot(limb.extremity))
            for (int j : limb.joints)
                heights[j] = std::clamp(rest[j].y(), 0.0, 0.1 * character.height);
    return heights;
}

std::vector<JointPin> plantedContacts(const Character &character, const Pose &pose, double tolerance)
{
    std::vector<JointPin> contacts;
    const std::vector<Limb> limbs = humanoidLimbs(character);
    if (limbs.empty() || character.height <= 0)
        return contacts;
    const Skeleton &s = character.skeleton;
    const std::vector<Vec3> rest = worldPositions(s, Pose::rest(s));
    const std::vector<Vec3> posed = worldPositions(s, pose);
    double sole = rest.front().y();
    for (const Vec3 &p : rest)
        sole = std::min(sole, p.y());
    sole = std::max(sole, 0.0);
    const double slack = tolerance * character.height;
    const std::vector<double> standing = footStandingHeights(character);
    for (const Limb &limb : limbs)
        for (int j : limb.joints) {
            const double ground = isFoot(limb.extremity) ? standing[j] : sole;
            if (posed[j].y() <= ground + slack)
                contacts.push_back({s.names[j], posed[j]});
        }
    return contacts;
}

} // namespace linea
