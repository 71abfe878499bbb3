// The canvas's stroke controller on its own: points in, a solved stroke and its converging
// animation out, with no window and no GL (canvas/strokecontroller.h).
#include "canvas/strokecontroller.h"
#include "canvas_testutil.h"
#include "document.h"
#include "view/orbitcamera.h"
#include "view/scenegeometry.h"

#include "skeleton/skeleton.h"

#include <QSignalSpy>
#include <QUndoStack>

#include <catch2/catch.hpp>

using namespace linea;

namespace {

/** The front view's pixels along the mannequin's head-left_foot line with its inner joints bent. */
std::vector<Vec2> bentHeadToFoot(const Document &document, const Camera &camera, const Viewport &viewport)
{
    const Character &c = *document.character();
    const BodyLine *line = c.findBodyLine("head-left_foot");
    REQUIRE(line != nullptr);
    Pose pose = Pose::rest(c.skeleton);
    for (size_t i = 1; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = Quat(Eigen::AngleAxisd(0.12, Vec3::UnitZ()));
    const auto world = worldPositions(c.skeleton, pose);
    std::vector<Vec2> pixels;
    for (size_t i = 0; i + 1 < line->joints.size(); ++i)
        for (int k = 0; k < 5; ++k)
            pixels.push_back(projectToPixels(
                camera, viewport,
                world[line->joints[i]] + (world[line->joints[i + 1]] - world[line->joints[i]]) * (k / 5.0)));
    return pixels;
}

} // namespace

TEST_CASE("the stroke controller poses the document from pointer positions alone, without GL", "[canvas]")
{
    Document document;
    document.setCharacter(makeMannequin());
    StrokeController strokes(&document);
    QSignalSpy changed(&strokes, &StrokeController::strokeChanged);
    const Viewport viewport{800, 600};
    OrbitCamera orbit;
    orbit.setPreset(ViewPreset::Front);
    orbit.frame(characterBounds(*document.character(), document.pose()), viewport);
    const std::vector<Vec2> points = bentHeadToFoot(document, orbit.camera(), viewport);

    strokes.begin(points.front(), -1, orbit.camera(), viewport);
    for (size_t i = 1; i < points.size(); ++i)
        strokes.extend(points[i], i < 10 ? 0.2 : 0.9);
    CHECK(strokes.isDrawing());
    CHECK(strokes.points().size() == points.size());
    CHECK(strokes.widths().front() < strokes.widths().back()); // pressure widens the line
    CHECK(changed.count() == int(points.size()));
    CHECK(strokes.previewCount() >= 1); // a live preview was solved while drawing
    CHECK(strokes.shownSkinning() != nullptr);
    CHECK(document.undoStack()->count() == 0); // nothing is in the document yet

    strokes.finish(false);
    CHECK_FALSE(strokes.isDrawing());
    CHECK(strokes.points().empty());
    REQUIRE(document.undoStack()->count() == 1);
    REQUIRE(document.project().keyframes.size() == 1);
    const Stroke &solved = document.project().keyframes[0].strokes.at(0);
    CHECK(solved.camera.eye == orbit.camera().eye); // drawn in the view it began in
    CHECK(solved.viewport.width == viewport.width);
    CHECK(strokes.animationFrames() > 2);
    CHECK(strokes.shownSkinning() != nullptr); // converging, shown instead of the document's pose
    test::waitMs(400);
    CHECK(strokes.shownSkinning() == nullptr); // done: the canvas shows the document's pose

    QSignalSpy refused(&strokes, &StrokeController::refused);
    strokes.begin({400, 300}, -1, orbit.camera(), viewport);
    strokes.extend({400.5, 300.2}, -1);
    strokes.finish(false);
    CHECK(refused.count() == 1);
    CHECK(document.undoStack()->count() == 1);
}
