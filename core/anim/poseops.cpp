// Whole poses put on a key (paste, mirror, breakdown) with its stroke history kept honest.
#include "anim/poseops.h"

#include "anim/keyframeops.h"
#include "anim/posedata.h"
#include "solve/strokehistory.h"

namespace linea {

const char *poseSourceId(PoseSource source)
{
    switch (source) {
    case PoseSource::Paste:
        return "paste";
    case PoseSource::PasteMirrored:
        return "paste_mirrored";
    case PoseSource::Mirror:
        return "mirror";
    case PoseSource::Breakdown:
        break;
    }
    return "breakdown";
}

namespace {

/** The pins moved onto the new pose: same joint (or its partner), at its position there. */
std::vector<JointPin> pinsOnPose(const Skeleton &sk, const std::vector<JointPin> &pins, const Pose &pose,
                                 const std::vector<int> *partner)
{
    const std::vector<Vec3> world = worldPositions(sk, pose);
    std::vector<JointPin> moved;
    for (const JointPin &pin : pins) {
        int j = sk.find(pin.joint);
        if (j < 0)
            continue; // a joint of another rig: nothing to hold
        if (partner && j < static_cast<int>(partner->size()))
            j = (*partner)[j];
        moved.push_back({sk.names[j], world[j]});
    }
    return moved;
}

} // namespace

Expected<int> setKeyframePose(Project &project, const Character &character, int frame, const Pose &pose,
                              PoseSource source, const std::vector<int> *pinPartner)
{
    const Skeleton &sk = character.skeleton;
    if (pose.rotations.size() != static_cast<size_t>(sk.size()) || !pose.isFinite())
        return makeError("the pose does not fit this character (" + std::to_string(pose.rotations.size()) +
                         " joints for its " + std::to_string(sk.size()) + "); copy a pose of this character");
    int index = findKeyframe(project, frame);
    if (index < 0) {
        Keyframe key;
        key.frame = frame;
        for (const Keyframe &k : project.keyframes)
            if (k.frame < frame)
                key.interpolation = k.interpolation; // the segment it splits keeps its mode
        auto added = addKeyframe(project, std::move(key));
        if (!added)
            return added.error();
        index = *added;
    }
    Keyframe &key = project.keyframes[index];
    if (!key.strokes.empty())
        key.replaced.push_back({poseSourceId(source), key.basePose, std::move(key.strokes)});
    key.strokes.clear();
    const PoseData data = toPoseData(sk, pose);
    key.basePose = data;
    key.pose = data;
    key.contacts = solvedContacts(character, pose);
    key.pins = pinsOnPose(sk, key.pins, pose, pinPartner);
    return index;
}

} // namespace linea
