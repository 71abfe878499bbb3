#include "view/onionskin.h"

#include "skeleton/skinning.h"
#include "solve/strokehistory.h"

#include <algorithm>
#include <cmath>

namespace linea {

std::vector<OnionGhost> onionGhosts(const Project &project, const Skeleton &skeleton, int currentFrame,
                                    const OnionSkinSettings &settings)
{
    std::vector<OnionGhost> ghosts;
    if (!settings.enabled || settings.opacity <= 0)
        return ghosts;
    const int count = static_cast<int>(project.keyframes.size());
    const auto first = std::find_if(project.keyframes.begin(), project.keyframes.end(),
                                    [&](const Keyframe &k) { return k.frame > currentFrame; });
    const int after = static_cast<int>(first - project.keyframes.begin());
    const int before = after - 1 - (after > 0 && project.keyframes[after - 1].frame == currentFrame);
    const auto add = [&](int index, int distance, bool isBefore) {
        OnionGhost g;
        g.frame = project.keyframes[index].frame;
        g.before = isBefore;
        g.opacity = static_cast<float>(settings.opacity * std::pow(0.6, distance));
        g.skinning = skinningTransforms(skeleton, keyframeFinalPose(project, skeleton, index));
        ghosts.push_back(std::move(g));
    };
    for (int k = 0; k < settings.before && before - k >= 0; ++k)
        add(before - k, k, true);
    for (int k = 0; k < settings.after && after + k < count; ++k)
        add(after + k, k, false);
    return ghosts;
}

} // namespace linea
