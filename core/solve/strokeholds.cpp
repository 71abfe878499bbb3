// StrokeSolver's contacts and pins (issue 13, "Contacts" and "Pins"). A foot or hand that touches
// the floor when the stroke starts and is not on the drawn line is planted; so is a limb whose
// end joint the user pinned. Problem (1) leaves those limbs out of its floor watch, and a second
// stage (two-bone IK, plantLimb) puts each one back where it was held once the line is solved:
// the knee bends instead of the foot sliding. Pins that no limb IK can keep (a joint on the drawn
// line, a hip, the spine) become held-point residuals of problem (1) itself.
#include "anim/footlock.h"
#include "solve/bodylinechoice.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace linea {

namespace {

bool onPath(std::span<const int> path, int joint)
{
    return std::find(path.begin(), path.end(), joint) != path.end();
}

} // namespace

void StrokeSolver::findHolds(const Character &character, const Stroke &stroke, const Pose &start)
{
    const Skeleton &sk = character.skeleton;
    mHolds.clear();
    mPins.clear();
    for (const JointPin &pin : stroke.pins)
        if (const int j = sk.find(pin.joint); j >= 0 && pin.position.allFinite())
            mPins.emplace_back(j, pin.position);
    const std::vector<Limb> limbs = humanoidLimbs(character);
    const std::vector<JointPin> touching =
        mOptions.floor ? plantedContacts(character, start, kContactTolerance) : std::vector<JointPin>{};
    for (const Limb &limb : limbs) {
        Hold hold;
        hold.limb = limb;
        hold.end = mWorld[limb.end];
        for (const JointPin &c : touching)
            if (std::any_of(limb.joints.begin(), limb.joints.end(), [&](int j) { return sk.names[j] == c.joint; }))
                hold.planted.push_back(c.joint);
        const auto pinned = std::find_if(mPins.begin(), mPins.end(), [&](const auto &p) { return p.first == limb.end; });
        if (pinned != mPins.end())
            hold.end.translation = pinned->second; // a pin wins over the floor contact
        else if (hold.planted.empty())
            continue;
        mHolds.push_back(std::move(hold));
    }
}

void StrokeSolver::markHolds(std::span<const int> path)
{
    const int n = static_cast<int>(mWorld.size());
    mFloorSkip.assign(n, 0);
    mHeld.clear();
    mTethers.clear();
    for (const Hold &hold : mHolds) {
        if (onPath(path, hold.limb.end) || onPath(path, hold.limb.middle))
            continue; // a limb on the drawn line follows the stroke
        mFloorSkip[hold.limb.middle] = 1;
        for (int j : hold.limb.joints)
            mFloorSkip[j] = 1;
        // Two-bone IK reaches the end only from within the limb's length (less a little, or
        // the knee would lock straight).
        const Vec3 upper = mWorld[hold.limb.upper].translation, middle = mWorld[hold.limb.middle].translation;
        // Never asks for more than the start pose has: a straight rest leg is already at full length.
        const double reach =
            std::max(0.995 * ((middle - upper).norm() + (mWorld[hold.limb.end].translation - middle).norm()),
                     (hold.end.translation - upper).norm());
        mTethers.push_back({hold.limb.upper, hold.end.translation, reach});
    }
    for (const auto &pin : mPins)
        if (!mFloorSkip[pin.first])
            mHeld.push_back(pin);
}

void StrokeSolver::plantHolds(const Character &character, std::span<const int> path, Pose &out,
                              std::vector<std::string> &contacts) const
{
    for (const Hold &hold : mHolds) {
        if (onPath(path, hold.limb.end) || onPath(path, hold.limb.middle))
            continue;
        plantLimb(character.skeleton, hold.limb, hold.end, out);
        contacts.insert(contacts.end(), hold.planted.begin(), hold.planted.end());
    }
}

Status StrokeSolver::checkStray(const Character &character, const Stroke &stroke) const
{
    if (!(mOptions.strayDistance > 0) || mPrepared.samples.empty() || !(character.height > 0))
        return {};
    const Projector projector(stroke.camera, stroke.viewport);
    // The character's height on screen, at the depth of its nearest joint to the camera's axis.
    double nearest = std::numeric_limits<double>::infinity(), depth = 0;
    for (const RigidTransform &w : mWorld) {
        const double z = (w.translation - projector.eye).dot(projector.frame.forward);
        if (z > Projector::kMinDepth)
            depth = depth == 0 ? z : std::min(depth, z);
    }
    if (depth <= 0)
        return {};
    const double reach = mOptions.strayDistance * character.height * projector.sy / depth;
    for (const RigidTransform &w : mWorld) {
        const Vec2 q = projector.project(w.translation);
        for (const Vec2 &p : mPrepared.samples)
            nearest = std::min(nearest, (p - q).norm());
        if (nearest <= reach)
            return {};
    }
    return makeError("the stroke is too far from the character to pose it: draw over or near the body");
}

} // namespace linea
