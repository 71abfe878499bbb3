#pragma once
// Test helper: a front-view stroke a user could draw through a body line of a character, bent at
// every joint, for tests that need a key posed by real strokes.

#include "character/character.h"
#include "math/camera.h"
#include "stroke/stroke.h"

#include <catch2/catch.hpp>

#include <string>

namespace linea::test {

/** A front-view stroke through `lineId` of `c`, bent by `bend` radians about Z at every joint. */
inline Stroke bentStroke(const Character &c, const std::string &lineId, double bend,
                         StrokeKind kind = StrokeKind::LineOfAction)
{
    const BodyLine *line = c.findBodyLine(lineId);
    REQUIRE(line != nullptr);
    Pose pose = Pose::rest(c.skeleton);
    for (size_t i = 1; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = Quat(Eigen::AngleAxisd(bend, Vec3::UnitZ()));
    const auto world = worldPositions(c.skeleton, pose);
    Stroke s;
    s.kind = kind;
    s.bodyLine = lineId;
    s.camera.eye = {0, 0.9, 4.5};
    s.camera.target = {0, 0.9, 0};
    s.viewport = {1280, 720};
    for (size_t i = 0; i + 1 < line->joints.size(); ++i)
        for (int k = 0; k < 6; ++k)
            s.points.push_back(projectToPixels(
                s.camera, s.viewport,
                world[line->joints[i]] + (world[line->joints[i + 1]] - world[line->joints[i]]) * (k / 6.0)));
    return s;
}

} // namespace linea::test
