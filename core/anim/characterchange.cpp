#include "anim/characterchange.h"

#include "anim/projectcharacter.h"
#include "solve/strokehistory.h"

#include <algorithm>
#include <cmath>

#include <vector>

namespace linea {

namespace {

std::vector<const BodyLine *> allLines(const Character &character)
{
    std::vector<const BodyLine *> lines;
    for (const BodyLine &line : character.bodyLines)
        lines.push_back(&line);
    for (const BodyLine &line : character.limbLines)
        lines.push_back(&line);
    return lines;
}

/** Old line id -> new id, when every line of each rig runs through the same joints on the other. */
std::optional<std::map<std::string, std::string>> matchLines(const Character &from, const Character &to,
                                                             const std::vector<int> &fromJoint)
{
    const std::vector<const BodyLine *> ours = allLines(from), theirs = allLines(to);
    if (ours.size() != theirs.size())
        return std::nullopt;
    std::map<std::vector<int>, std::string> byJoints;
    for (const BodyLine *line : ours)
        byJoints.emplace(line->joints, line->id);
    std::map<std::string, std::string> ids;
    for (const BodyLine *line : theirs) {
        std::vector<int> joints;
        for (int j : line->joints)
            joints.push_back(fromJoint[j]);
        const auto it = byJoints.find(joints);
        if (it == byJoints.end() || !ids.emplace(it->second, line->id).second)
            return std::nullopt;
    }
    return ids;
}

/** Joint names, line ids, rotations and world positions of the old rig, as the new rig has them. */
class Carrier
{
public:
    Carrier(const Character &from, const Character &to, const CharacterMatch &match)
        : mLines(match.lineIds), mMapping(match.skeleton.mapping),
          mIdentity(match.skeleton.mapping.isIdentity())
    {
        const Skeleton &a = from.skeleton, &b = to.skeleton;
        const std::vector<RigidTransform> restA = restWorldTransforms(a), restB = restWorldTransforms(b);
        mToName.resize(a.names.size());
        mTurn.resize(a.names.size());
        for (int j = 0; j < b.size(); ++j) {
            const int f = match.skeleton.fromJoint[j];
            mFromIndex.emplace(a.names[f], f);
            mToName[f] = b.names[j];
            // A rotation relative to rest turns the joint by R0 rot R0^-1 in the world; the new
            // rest R0' gives the same turn with C^-1 rot C, C = R0^-1 R0' (identity: kept as is).
            const Quat c = (restA[f].rotation.conjugate() * restB[j].rotation).normalized();
            if (std::abs(std::abs(c.w()) - 1) > 1e-15)
                mTurn[f] = c;
        }
    }

    Vec3 point(const Vec3 &p) const { return mIdentity ? p : mMapping.apply(p); }

    /** The new rig's name of an old joint; a name the old rig did not have stays (it poses nothing). */
    std::string joint(const std::string &name) const
    {
        const auto it = mFromIndex.find(name);
        return it == mFromIndex.end() ? name : mToName[it->second];
    }

    /** A line id on the new rig ("auto" and unknown ids stay as they are). */
    std::string line(const std::string &id) const
    {
        const auto it = mLines.find(id);
        return it == mLines.end() ? id : it->second;
    }

    PoseData pose(const PoseData &data) const
    {
        PoseData out;
        out.root = point(data.root);
        for (const auto &[name, q] : data.rotations)
            if (const auto it = mFromIndex.find(name); it != mFromIndex.end()) {
                const std::optional<Quat> &c = mTurn[it->second];
                out.rotations.emplace(mToName[it->second],
                                      c ? Quat((c->conjugate() * q * *c).normalized()) : q);
            }
        for (const auto &[name, q] : data.rotations) // kept, as a file keeps them: they pose nothing
            if (!mFromIndex.count(name))
                out.rotations.emplace(name, q);
        return out;
    }

    void pins(std::vector<JointPin> &pins) const
    {
        for (JointPin &pin : pins) {
            pin.joint = joint(pin.joint);
            pin.position = point(pin.position);
        }
    }

    void stroke(Stroke &stroke) const
    {
        stroke.bodyLine = line(stroke.bodyLine);
        stroke.camera.eye = point(stroke.camera.eye); // the view moves with the world: same pixels
        stroke.camera.target = point(stroke.camera.target);
        pins(stroke.pins);
        if (stroke.result) {
            stroke.result->bodyLine = line(stroke.result->bodyLine);
            for (std::string &contact : stroke.result->contacts)
                contact = joint(contact);
        }
    }

    void keyframe(Keyframe &key) const
    {
        if (key.basePose)
            key.basePose = pose(*key.basePose);
        if (key.pose)
            key.pose = pose(*key.pose);
        pins(key.pins);
        pins(key.contacts);
        for (Stroke &s : key.strokes)
            stroke(s);
        for (ReplacedHistory &history : key.replaced) {
            if (history.basePose)
                history.basePose = pose(*history.basePose);
            for (Stroke &s : history.strokes)
                stroke(s);
        }
    }

private:
    std::map<std::string, int, std::less<>> mFromIndex; ///< old joint name -> old index
    std::vector<std::string> mToName;                   ///< per old joint, its name on the new rig
    std::vector<std::optional<Quat>> mTurn;             ///< per old joint, C where the rests differ
    std::map<std::string, std::string> mLines;
    WorldMapping mMapping;
    bool mIdentity;
};

/**
 * Where `to` stands at rest as `from` stood (its root's rest height and its height, in the new
 * units), or nullopt when it stands there already. A rig without a mesh stands on its lowest
 * joint: the mannequin's BVH on its toe joints, 2 cm lower than the mannequin on its soles, which
 * would plant its feet otherwise in every later solve with the floor on.
 */
std::optional<CharacterPlacement> placementAsBefore(const Character &from, const Character &to,
                                                    const WorldMapping &mapping)
{
    const double was = mapping.apply(restWorldTransforms(from.skeleton)[0].translation).y();
    const double is = restWorldTransforms(to.skeleton)[0].translation.y();
    const CharacterPlacement placement{to.floorOffset + (was - is), mapping.scale * from.height};
    const double size = std::max(to.height, placement.height);
    if (std::abs(was - is) <= 1e-12 * size && std::abs(placement.height - to.height) <= 1e-12 * size)
        return std::nullopt; // the rig itself again (or one that stands alike): nothing to keep
    return placement;
}

/** Forgets what belongs to the old rig, so that the strokes alone pose the new one. */
void forgetOldRig(Project &project)
{
    project.humanoid.clear(); // it names the old rig's joints
    project.characterPlacement.reset(); // the new rig stands on its own lowest point
    for (Keyframe &key : project.keyframes) {
        key.basePose.reset(); // a pose of the old rig: its joints and proportions are not the new one's
        if (!key.strokes.empty())
            key.pose.reset();
        key.pins.clear(); // the old rig's joints, at its size; contacts are found again
        for (Stroke &stroke : key.strokes) {
            stroke.result.reset();
            stroke.pins.clear();
        }
        for (ReplacedHistory &history : key.replaced) { // kept as strokes; never replayed
            history.basePose.reset();
            for (Stroke &stroke : history.strokes) {
                stroke.result.reset();
                stroke.pins.clear();
            }
        }
    }
}

} // namespace

void scaleViews(Project &project, const Character &from, const Character &to)
{
    if (!(from.height > 0) || !(to.height > 0) || to.height == from.height)
        return;
    // About the origin, where every character stands at rest: the floor stays the floor.
    const double s = to.height / from.height;
    const auto scale = [s](Camera &camera) {
        camera.eye *= s;
        camera.target *= s;
    };
    for (Keyframe &key : project.keyframes) {
        for (Stroke &stroke : key.strokes)
            scale(stroke.camera);
        for (ReplacedHistory &history : key.replaced)
            for (Stroke &stroke : history.strokes)
                scale(stroke.camera);
    }
    if (project.shotCamera)
        scale(project.shotCamera->camera);
}

std::optional<CharacterMatch> matchSameCharacter(const Character &from, const Character &to)
{
    std::optional<SkeletonMatch> skeleton = matchSameSkeleton(from.skeleton, to.skeleton);
    if (!skeleton)
        return std::nullopt;
    std::optional<std::map<std::string, std::string>> lines = matchLines(from, to, skeleton->fromJoint);
    if (!lines)
        return std::nullopt;
    return CharacterMatch{std::move(*skeleton), std::move(*lines)};
}

void carryOverProject(Project &project, const Character &from, const Character &to,
                      const CharacterMatch &match)
{
    const Carrier carrier(from, to, match);
    for (Keyframe &key : project.keyframes)
        carrier.keyframe(key);
    for (auto &entry : project.humanoid)
        entry.second = carrier.joint(entry.second);
    if (project.shotCamera) { // the shot moves with the world, as the strokes' cameras: same pixels
        project.shotCamera->camera.eye = carrier.point(project.shotCamera->camera.eye);
        project.shotCamera->camera.target = carrier.point(project.shotCamera->camera.target);
    }
}

Expected<CharacterChange> changeCharacter(Project &project, const Character *from, Character &to,
                                          const std::string &spec, const SolveOptions &options)
{
    Project changed = project;
    changed.character = spec;
    CharacterChange change;
    Character placed = to;
    const std::optional<CharacterMatch> match = from ? matchSameCharacter(*from, to) : std::nullopt;
    if (match) {
        changed.characterPlacement = placementAsBefore(*from, to, match->skeleton.mapping);
        if (changed.characterPlacement)
            placeCharacter(placed, *changed.characterPlacement);
        carryOverProject(changed, *from, placed, *match);
        // Keys whose strokes were never solved (a hand-written file) are solved as on open.
        if (Status s = solveMissingPoses(changed, placed); !s)
            return s.error();
        change.sameSkeleton = match->skeleton.mapping;
    } else {
        forgetOldRig(changed);
        if (from)
            scaleViews(changed, *from, to);
        if (Status s = solveKeyframes(changed, placed, options); !s)
            return s.error();
    }
    project = std::move(changed);
    to = std::move(placed);
    return change;
}

} // namespace linea
