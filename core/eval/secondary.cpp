#include "eval/secondary.h"

#include "anim/contacts.h"
#include "skeleton/hierarchy.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

/** Joints from the base of the neck (the head's first joint below the arms' branch) to the head's tip. */
std::vector<int> neckAndHead(const Character &ch, int shoulder)
{
    const Skeleton &sk = ch.skeleton;
    const int head = ch.humanoid->joint(Extremity::Head);
    std::vector<int> chain;
    if (head < 0)
        return chain;
    for (int j = extremityTip(sk, head); j >= 0 && j != head; j = sk.parents[j])
        chain.push_back(j);
    chain.push_back(head);
    for (int j = sk.parents[head]; j >= 0 && !isAncestorOrSelf(sk, j, shoulder); j = sk.parents[j])
        chain.push_back(j);
    std::reverse(chain.begin(), chain.end());
    return chain;
}

double distanceToSegment(const Vec3 &p, const Vec3 &a, const Vec3 &b)
{
    const Vec3 d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * d)).norm();
}

double distanceToChain(const std::vector<Vec3> &world, const std::vector<int> &chain, const Vec3 &p)
{
    double best = chain.empty() ? 0.0 : (p - world[chain.front()]).norm();
    for (size_t i = 0; i + 1 < chain.size(); ++i)
        best = std::min(best, distanceToSegment(p, world[chain[i]], world[chain[i + 1]]));
    return best;
}

} // namespace

std::vector<unsigned char> movedChain(const Character &ch, const BodyLine &line, const BodyLine *primary)
{
    const Skeleton &sk = ch.skeleton;
    std::vector<unsigned char> moved(sk.size(), 0);
    if (!primary) {
        std::fill(moved.begin(), moved.end(), 1);
        return moved;
    }
    // As the solver decides (PoseSolver::prepare): a joint turns only if nothing locked hangs below it.
    std::vector<unsigned char> belowLocked(sk.size(), 0);
    for (int j : primary->joints)
        belowLocked[j] = 1;
    for (int j : lineRiders(sk, *primary))
        belowLocked[j] = 1;
    for (int j = sk.size() - 1; j >= 0; --j)
        if (belowLocked[j] && sk.parents[j] >= 0)
            belowLocked[sk.parents[j]] = 1;
    for (int j : line.joints)
        if (!belowLocked[j])
            moved[j] = 1;
    // Joints are in topological order: a descendant of a moved joint moves with it.
    for (int j = 0; j < sk.size(); ++j)
        if (sk.parents[j] >= 0 && moved[sk.parents[j]])
            moved[j] = 1;
    return moved;
}

double outsideChainMove(const Character &ch, const std::string &solvedLine, const std::string &primaryLine,
                        const Pose &start, const Pose &solved)
{
    const BodyLine *line = ch.findBodyLine(solvedLine);
    if (!line)
        return 0;
    const BodyLine *primary = primaryLine.empty() ? nullptr : ch.findBodyLine(primaryLine);
    const std::vector<unsigned char> moved = movedChain(ch, *line, primary);
    const Skeleton &sk = ch.skeleton;
    const auto rest = worldPositions(sk, Pose::rest(sk));
    double length = 0;
    for (size_t i = 0; i + 1 < line->joints.size(); ++i)
        length += (rest[line->joints[i + 1]] - rest[line->joints[i]]).norm();
    const auto before = worldPositions(sk, start), after = worldPositions(sk, solved);
    double most = 0;
    for (int j = 0; j < sk.size(); ++j)
        if (!moved[j])
            most = std::max(most, (after[j] - before[j]).norm());
    return length > 0 ? most / length : 0.0;
}

bool shoulderIntoHead(const Character &ch, const Pose &start, const Pose &target, const Pose &solved)
{
    if (!ch.humanoid)
        return false;
    const Skeleton &sk = ch.skeleton;
    const auto s = worldPositions(sk, start), t = worldPositions(sk, target), x = worldPositions(sk, solved);
    for (const Limb &arm : humanoidLimbs(ch)) {
        if (arm.extremity != Extremity::LeftHand && arm.extremity != Extremity::RightHand)
            continue;
        const std::vector<int> neck = neckAndHead(ch, arm.upper);
        if (neck.size() < 2)
            continue;
        const double atStart = distanceToChain(s, neck, s[arm.upper]);
        const double allowed = std::min(atStart, distanceToChain(t, neck, t[arm.upper])) -
                               kShoulderShrugTolerance * atStart;
        if (distanceToChain(x, neck, x[arm.upper]) < allowed)
            return true;
    }
    return false;
}

} // namespace linea
