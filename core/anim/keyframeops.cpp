#include "anim/keyframeops.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace linea {

namespace {

Status checkFrame(const Project &project, int frame)
{
    if (frame < 0 || frame >= project.length)
        return makeError("frame " + std::to_string(frame) + " is outside the sequence (0 to " +
                         std::to_string(project.length - 1) + "); lengthen the sequence first");
    return {};
}

Error noKeyframe(int frame)
{
    return makeError("there is no keyframe at frame " + std::to_string(frame));
}

Error frameTaken(int frame)
{
    return makeError("frame " + std::to_string(frame) + " already has a keyframe; pick a free frame");
}

int insertSorted(Project &project, Keyframe keyframe)
{
    const auto pos = std::lower_bound(project.keyframes.begin(), project.keyframes.end(), keyframe.frame,
                                      [](const Keyframe &k, int f) { return k.frame < f; });
    const auto inserted = project.keyframes.insert(pos, std::move(keyframe)); // may reallocate
    return static_cast<int>(inserted - project.keyframes.begin());
}

} // namespace

int findKeyframe(const Project &project, int frame)
{
    const auto pos = std::lower_bound(project.keyframes.begin(), project.keyframes.end(), frame,
                                      [](const Keyframe &k, int f) { return k.frame < f; });
    if (pos == project.keyframes.end() || pos->frame != frame)
        return -1;
    return static_cast<int>(pos - project.keyframes.begin());
}

const Keyframe *keyframeAt(const Project &project, int frame)
{
    const int i = findKeyframe(project, frame);
    return i < 0 ? nullptr : &project.keyframes[i];
}

Status validateKeyframes(const Project &project)
{
    if (!(project.fps >= kMinFps && project.fps <= kMaxFps))
        return makeError("fps must be between 1 and 1000");
    if (project.length < 1 || project.length > kMaxSequenceLength)
        return makeError("the sequence length must be between 1 and 1000000 frames");
    for (size_t i = 0; i < project.keyframes.size(); ++i) {
        const int frame = project.keyframes[i].frame;
        if (Status s = checkFrame(project, frame); !s)
            return makeError("keyframe " + std::to_string(i) + ": " + s.message());
        if (i > 0 && frame <= project.keyframes[i - 1].frame)
            return makeError("keyframes must be sorted with unique frames (frame " + std::to_string(frame) +
                             " follows frame " + std::to_string(project.keyframes[i - 1].frame) + ")");
    }
    return {};
}

Expected<int> addKeyframe(Project &project, Keyframe keyframe)
{
    if (Status s = checkFrame(project, keyframe.frame); !s)
        return s.error();
    if (findKeyframe(project, keyframe.frame) >= 0)
        return frameTaken(keyframe.frame);
    return insertSorted(project, std::move(keyframe));
}

Expected<Keyframe> removeKeyframe(Project &project, int frame)
{
    const int i = findKeyframe(project, frame);
    if (i < 0)
        return noKeyframe(frame);
    Keyframe removed = std::move(project.keyframes[i]);
    project.keyframes.erase(project.keyframes.begin() + i);
    return removed;
}

Expected<int> moveKeyframe(Project &project, int from, int to)
{
    const int i = findKeyframe(project, from);
    if (i < 0)
        return noKeyframe(from);
    if (from == to)
        return i;
    if (Status s = checkFrame(project, to); !s)
        return s.error();
    if (findKeyframe(project, to) >= 0)
        return frameTaken(to);
    Keyframe moved = std::move(project.keyframes[i]);
    project.keyframes.erase(project.keyframes.begin() + i);
    moved.frame = to;
    return insertSorted(project, std::move(moved));
}

Expected<int> duplicateKeyframe(Project &project, int from, int to)
{
    const Keyframe *source = keyframeAt(project, from);
    if (!source)
        return noKeyframe(from);
    Keyframe copy = *source;
    copy.frame = to;
    return addKeyframe(project, std::move(copy));
}

Expected<Interpolation> setKeyframeInterpolation(Project &project, int frame, Interpolation interpolation)
{
    const int i = findKeyframe(project, frame);
    if (i < 0)
        return noKeyframe(frame);
    const Interpolation old = project.keyframes[i].interpolation;
    project.keyframes[i].interpolation = interpolation;
    return old;
}

Expected<bool> setKeyframeBreakdown(Project &project, int frame, bool breakdown)
{
    const int i = findKeyframe(project, frame);
    if (i < 0)
        return noKeyframe(frame);
    return std::exchange(project.keyframes[i].breakdown, breakdown);
}

Expected<int> setSequenceLength(Project &project, int length)
{
    if (length < 1 || length > kMaxSequenceLength)
        return makeError("the sequence length must be between 1 and 1000000 frames");
    if (!project.keyframes.empty() && project.keyframes.back().frame >= length)
        return makeError("the keyframe at frame " + std::to_string(project.keyframes.back().frame) +
                         " would fall outside a sequence of " + std::to_string(length) +
                         " frames; move or remove it first");
    const int old = project.length;
    project.length = length;
    return old;
}

Expected<double> setSequenceFps(Project &project, double fps)
{
    if (!std::isfinite(fps) || fps < kMinFps || fps > kMaxFps)
        return makeError("fps must be between 1 and 1000");
    const double old = project.fps;
    project.fps = fps;
    return old;
}

} // namespace linea
