// libFuzzer target: stroke -> preparation -> curve fit -> solve, on the mannequin. A stroke is
// refused with a message or solved to a finite pose of unit quaternions, never anything else.
//
// Input: byte 0 is the mode, bytes 1-2 a little-endian count, the rest the points.
//   mode & 1   points are raw doubles (NaN, infinities, huge and tiny values), else 16-bit pixels
//   mode & 2   a secondary stroke, else a line of action
//   mode & 4   body line head-left_foot, else "auto"
//   mode & 8   the points given are repeated, each copy shifted, up to count * 100000 / 65535
//              points: strokes of up to 100,000 points from a few bytes of input
//   mode & 16  the coordinates are scaled by 1e300 (mode & 32: by 1e-300)
#include "anim/posedata.h"
#include "character/character.h"
#include "solve/strokehistory.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace {

constexpr size_t kMaxPoints = 100000;

std::vector<linea::Vec2> readPoints(const std::uint8_t *data, size_t size, bool rawDoubles)
{
    std::vector<linea::Vec2> points;
    const size_t stride = rawDoubles ? 16 : 4;
    for (size_t i = 0; i + stride <= size && points.size() < kMaxPoints; i += stride) {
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

// Tiles the points to `count`, each copy moved by a few pixels, so the stroke loops over itself.
void repeat(std::vector<linea::Vec2> &points, size_t count)
{
    if (points.empty())
        return;
    const size_t given = points.size();
    points.reserve(count);
    for (size_t i = given; i < count; ++i)
        points.push_back(points[i % given] + linea::Vec2(0.5 * double(i / given), 0.25 * double(i / given)));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, size_t size)
{
    static const linea::Character character = linea::makeMannequin();
    if (size < 3)
        return 0;
    const std::uint8_t mode = data[0];
    const size_t count = (size_t(data[1]) | size_t(data[2]) << 8) * kMaxPoints / 65535;
    linea::Stroke stroke;
    stroke.points = readPoints(data + 3, size - 3, mode & 1);
    if (mode & 8)
        repeat(stroke.points, count);
    if (mode & 48)
        for (linea::Vec2 &p : stroke.points)
            p *= (mode & 16) ? 1e300 : 1e-300;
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
