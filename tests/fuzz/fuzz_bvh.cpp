// libFuzzer target: our BVH reader. Any input either fails with a message or gives a valid
// skeleton and finite poses of the right size.
#include "io/bvhreader.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, size_t size)
{
    const auto clip = linea::parseBvh(std::string_view(reinterpret_cast<const char *>(data), size));
    if (!clip) {
        if (clip.message().empty())
            std::abort();
        return 0;
    }
    if (!clip->skeleton.validate())
        std::abort();
    for (const linea::Pose &pose : clip->frames)
        if (pose.rotations.size() != clip->skeleton.names.size() || !pose.isFinite())
            std::abort();
    return 0;
}
