#include "anim/pinops.h"

#include "anim/keyframeops.h"

#include <algorithm>
#include <string>

namespace linea {

const JointPin *findPin(const std::vector<JointPin> &pins, std::string_view joint)
{
    const auto it =
        std::find_if(pins.begin(), pins.end(), [&](const JointPin &p) { return p.joint == joint; });
    return it == pins.end() ? nullptr : &*it;
}

Expected<std::optional<JointPin>> setPin(Project &project, int frame, JointPin pin)
{
    const int index = findKeyframe(project, frame);
    if (index < 0)
        return makeError("there is no keyframe at frame " + std::to_string(frame) + "; add one first");
    if (pin.joint.empty() || !pin.position.allFinite())
        return makeError("a pin needs a joint and a finite position");
    std::vector<JointPin> &pins = project.keyframes[index].pins;
    for (JointPin &existing : pins)
        if (existing.joint == pin.joint)
            return std::optional<JointPin>(std::exchange(existing, std::move(pin)));
    pins.push_back(std::move(pin));
    return std::optional<JointPin>();
}

Expected<JointPin> removePin(Project &project, int frame, std::string_view joint)
{
    const int index = findKeyframe(project, frame);
    if (index < 0)
        return makeError("there is no keyframe at frame " + std::to_string(frame));
    std::vector<JointPin> &pins = project.keyframes[index].pins;
    const auto it =
        std::find_if(pins.begin(), pins.end(), [&](const JointPin &p) { return p.joint == joint; });
    if (it == pins.end())
        return makeError("the keyframe at frame " + std::to_string(frame) + " has no pin on " +
                         std::string(joint));
    JointPin removed = std::move(*it);
    pins.erase(it);
    return removed;
}

} // namespace linea
