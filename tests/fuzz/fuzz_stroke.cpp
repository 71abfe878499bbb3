// libFuzzer target: stroke -> preparation -> curve fit -> solve, on the mannequin. The first byte
// picks how the rest is read: raw doubles (NaN, infinities, huge and tiny values) or 16-bit pixel
// coordinates; the stroke kind; and a fixed or automatic body line. A stroke is refused with a
// message or solved to a finite pose of unit quaternions, never anything else.
#include "anim/posedata.h"
#include "character/character.h"
#include "solve/strokehistory.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace {

std::vector<linea::Vec2> readPoints(const std::uint8_t *data, size_t size, bool rawDoubles)
{
    std::vector<linea::Vec2> points;
    const size_t stride = rawDoubles ? 16 : 4;
    for (size_t i = 0; i + stride <= size && points.size() < 100000; i += stride) {
        if (rawDoubles) {
            double xy[2];
            std::memcpy(xy, data + i, 16);
            points.emplace_back(xy[0], xy[1]);
        } else {
            std::uint16_t xy[2];
            std::memcpy(xy, data + i, 4);
            points.emplace_back(xy[0] * (1280.0 / 65535.0), xy[1] * (720.0 / 65535.0));
        }
    }
    return points;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, size_t size)
{
    static const linea::Character character = linea::makeMannequin();
    if (size < 1)
        return 0;
    const std::uint8_t mode = data[0];
    linea::Stroke stroke;
    stroke.points = readPoints(data + 1, size - 1, mode & 1);
    stroke.kind = (mode & 2) ? linea::StrokeKind::Secondary : linea::StrokeKind::LineOfAction;
    stroke.bodyLine = (mode & 4) ? "head-left_foot" : "auto";
    linea::Project project;
    linea::Keyframe key;
    key.strokes.push_back(stroke);
    project.keyframes.push_back(key);

    const linea::Status status = linea::solveKeyframes(project, character);
    if (!status) {
        if (status.message().empty())
            std::abort();
        return 0;
    }
    const auto &pose = project.keyframes[0].pose;
    if (!pose || !pose->root.allFinite())
        std::abort();
    for (const auto &[name, q] : pose->rotations)
        if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-6)
            std::abort();
    return 0;
}
