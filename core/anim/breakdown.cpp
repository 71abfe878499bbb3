// Breakdown keys: a pose between the two neighbouring keys, favouring one, as playback blends.
#include "anim/breakdown.h"

#include "anim/footlock.h"
#include "anim/posedata.h"
#include "anim/poseops.h"
#include "anim/sampler.h"
#include "solve/strokehistory.h"

#include <cmath>
#include <string>

namespace linea {

Expected<BreakdownNeighbours> breakdownNeighbours(const Project &project, int frame)
{
    BreakdownNeighbours n;
    for (int i = 0; i < static_cast<int>(project.keyframes.size()); ++i) {
        if (project.keyframes[i].frame < frame)
            n.previous = i;
        else if (project.keyframes[i].frame > frame && n.next < 0)
            n.next = i;
    }
    if (n.previous < 0 || n.next < 0)
        return makeError("no keys on both sides of frame " + std::to_string(frame) +
                         " to break down between; add a key " +
                         (n.previous < 0 && n.next < 0 ? std::string("before and after it")
                          : n.previous < 0             ? std::string("before it")
                                                       : std::string("after it")));
    return n;
}

Expected<Pose> breakdownPose(const Project &project, const Character &character, int frame, double favour)
{
    if (!std::isfinite(favour) || favour < 0 || favour > 1)
        return makeError("the breakdown's favour must be between 0 and 100 %");
    auto neighbours = breakdownNeighbours(project, frame);
    if (!neighbours)
        return neighbours.error();
    const Skeleton &sk = character.skeleton;
    // The two keys alone, as one linear segment: the sampler's blend at u = favour, with its
    // foot lock between their contacts (a step would hold, and the ease would retime it).
    AnimationTrack track;
    std::vector<std::vector<JointPin>> contacts;
    int k = 0;
    for (const int index : {neighbours->previous, neighbours->next}) {
        SequenceKey key;
        key.frame = k++;
        key.interpolation = Interpolation::Linear;
        key.pose = keyframeFinalPose(project, sk, index);
        track.keys.push_back(std::move(key));
        contacts.push_back(project.keyframes[index].contacts);
    }
    auto baked = BakedSequence::bake(sk, track);
    if (!baked)
        return baked.error();
    baked->setLimbLocks(sk, findLimbLocks(character, track.keys, contacts));
    baked->setJointLimits(sk, humanoidJointLimits(character));
    if (project.floor) // as playback shows the frames between: no foot through the floor
        baked->setFootGuards(sk, footGuards(character));
    return samplePose(*baked, favour);
}

Expected<int> insertBreakdown(Project &project, const Character &character, int frame, double favour)
{
    auto pose = breakdownPose(project, character, frame, favour);
    if (!pose)
        return pose.error();
    auto index = setKeyframePose(project, character, frame, *pose, PoseSource::Breakdown);
    if (!index)
        return index;
    project.keyframes[*index].breakdown = true;
    return index;
}

} // namespace linea
