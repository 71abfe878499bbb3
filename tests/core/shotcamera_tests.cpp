// The project's shot camera (issue 15): read, written and validated in the project file, and its
// geometry: whether a view is the shot, where the shot's frame lies in it, strokes lifted into it.
#include <catch2/catch.hpp>

#include "projectdiff.h"
#include "testfiles.h"

#include "character/character.h"
#include "project/projectio.h"
#include "skeleton/skeleton.h"
#include "view/canvasoverlay.h"
#include "view/orbitcamera.h"
#include "view/shotcamera.h"

#include <string>

using namespace linea;

namespace {

ShotCamera threeQuarterShot()
{
    OrbitCamera orbit;
    orbit.setPreset(ViewPreset::ThreeQuarter);
    orbit.target = {0.1, 0.95, -0.2};
    orbit.distance = 3.7;
    return shotFromView(orbit.camera(), {1366, 768});
}

std::string withShot(const std::string &shot)
{
    return R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin",
      "fps": 24, "length": 48, "keyframes": [], "shot_camera": )" +
           shot + "}";
}

std::string refusal(const std::string &text)
{
    auto parsed = parseProject(text);
    REQUIRE_FALSE(parsed);
    return parsed.message();
}

const std::string kGoodCamera = R"({"eye": [0, 1, 4], "target": [0, 1, 0], "up": [0, 1, 0], "fov_deg": 40})";

} // namespace

TEST_CASE("a shot camera survives a save and load round trip bit for bit", "[shot]")
{
    Project p;
    p.shotCamera = threeQuarterShot();
    const std::string text = serializeProject(p);
    CHECK(text.find("\"shot_camera\": {\"camera\": {\"eye\": [") != std::string::npos);
    auto back = parseProject(text);
    REQUIRE(back);
    REQUIRE(back->shotCamera);
    CHECK(test::diffProjects(*back, p) == "");
    CHECK(serializeProject(*back) == text);
}

TEST_CASE("projects without a shot camera load and save without one", "[shot]")
{
    auto old = parseProject(R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin",
      "fps": 24, "length": 48, "keyframes": []})");
    REQUIRE(old);
    CHECK_FALSE(old->shotCamera);
    CHECK(serializeProject(*old).find("shot_camera") == std::string::npos);
    // A file checked in before the shot camera existed (full.linea, every field, has one now).
    auto project = loadProject(std::string(LINEA_TEST_DATA_DIR) + "/two_keyframes.linea");
    REQUIRE(project);
    CHECK_FALSE(project->shotCamera);
}

TEST_CASE("bad shot cameras are refused with their JSON path and the problem", "[shot]")
{
    CHECK(refusal(withShot("42")) == "shot_camera: expected an object, got 42");
    CHECK(refusal(withShot(R"({"viewport": [800, 600]})")) == "shot_camera.camera: missing");
    CHECK(refusal(withShot(R"({"camera": )" + kGoodCamera + "}")) == "shot_camera.viewport: missing");
    CHECK(refusal(withShot(R"({"camera": )" + kGoodCamera + R"(, "viewport": [800]})")) ==
          "shot_camera.viewport: expected [width, height] in pixels, got [800]");
    CHECK(refusal(withShot(R"({"camera": )" + kGoodCamera + R"(, "viewport": [800, 0]})")) ==
          "shot_camera.viewport: expected a positive [width, height] in pixels, got [800, 0]");
    const std::string zeroFov = R"({"eye": [0, 1, 4], "target": [0, 1, 0], "up": [0, 1, 0], "fov_deg": 0})";
    CHECK(refusal(withShot(R"({"camera": )" + zeroFov + R"(, "viewport": [800, 600]})")) ==
          "shot_camera.camera.fov_deg: expected a number in (0, 180), got 0");
    const std::string noDirection =
        R"({"eye": [0, 1, 0], "target": [0, 1, 0], "up": [0, 1, 0], "fov_deg": 40})";
    CHECK(refusal(withShot(R"({"camera": )" + noDirection + R"(, "viewport": [800, 600]})")) ==
          "shot_camera.camera: eye and target are the same point; the camera has no viewing direction");
    const std::string noEye = R"({"target": [0, 1, 0], "up": [0, 1, 0], "fov_deg": 40})";
    CHECK(refusal(withShot(R"({"camera": )" + noEye + R"(, "viewport": [800, 600]})")) ==
          "shot_camera.camera.eye: missing");
    // Saving checks it too: a bad camera never reaches the disk.
    Project p;
    p.shotCamera = threeQuarterShot();
    p.shotCamera->camera.up = Vec3::Zero();
    auto bad = validateProject(p);
    REQUIRE_FALSE(bad);
    CHECK(bad.message().rfind("shot_camera.camera.up:", 0) == 0);
}

TEST_CASE("the orbit view made from a shot camera is the shot camera", "[shot]")
{
    const ShotCamera shot = threeQuarterShot();
    CHECK(isShotView(shot, orbitFromCamera(shot.camera).camera()));
    OrbitCamera turned = orbitFromCamera(shot.camera);
    turned.orbit(1, 0); // one pixel of a drag is another view
    CHECK_FALSE(isShotView(shot, turned.camera()));
}

TEST_CASE("the shot's frame is centred and scaled by the heights in a view of another size", "[shot]")
{
    const ShotCamera shot = threeQuarterShot(); // 1366 x 768
    auto same = shotFrameInView(shot, shot.camera, shot.viewport);
    REQUIRE(same);
    CHECK(same->topLeft.isZero());
    CHECK(same->size.isApprox(Vec2(1366, 768)));
    auto taller = shotFrameInView(shot, shot.camera, {800, 900}); // narrower: the frame spills over the sides
    REQUIRE(taller);
    CHECK(taller->size.isApprox(Vec2(1366 * 900.0 / 768, 900)));
    CHECK(taller->topLeft.isApprox(Vec2(400 - taller->size.x() / 2, 0)));
    // A point of the scene is at the same place in the frame in both views.
    const Vec3 p(0.3, 1.4, 0.1);
    const Vec2 inShot = projectToPixels(shot.camera, shot.viewport, p);
    const Vec2 inTaller = projectToPixels(shot.camera, {800, 900}, p);
    CHECK(((inTaller - taller->topLeft) / (900.0 / 768)).isApprox(inShot, 1e-9));
    OrbitCamera away = orbitFromCamera(shot.camera);
    away.setPreset(ViewPreset::Side);
    CHECK_FALSE(shotFrameInView(shot, away.camera(), shot.viewport));
}

TEST_CASE("a stroke drawn from the side is lifted into the shot at its line's depth", "[shot]")
{
    const ShotCamera shot = shotFromView(OrbitCamera{}.camera(), {800, 600}); // from the front
    OrbitCamera side;
    side.setPreset(ViewPreset::Side);
    Stroke stroke;
    stroke.camera = side.camera();
    stroke.viewport = {1000, 700};
    // Points of a line in the plane x = 0.2 (facing the side camera), drawn from the side.
    std::vector<Vec3> line;
    for (int i = 0; i <= 10; ++i)
        line.emplace_back(0.2, 0.4 + 0.1 * i, -0.3 + 0.05 * i);
    for (const Vec3 &p : line)
        stroke.points.push_back(projectToPixels(stroke.camera, stroke.viewport, p));
    const std::vector<Vec2> lifted =
        liftedStrokePixels(stroke, stroke.points, line[5], shot.camera, {1200, 900});
    REQUIRE(lifted.size() == line.size());
    for (size_t i = 0; i < line.size(); ++i)
        CHECK((lifted[i] - projectToPixels(shot.camera, {1200, 900}, line[i])).norm() < 1e-6);
    // Lifted into its own camera, a stroke is where it was drawn.
    const std::vector<Vec2> own =
        liftedStrokePixels(stroke, stroke.points, line[0], stroke.camera, stroke.viewport);
    REQUIRE(own.size() == stroke.points.size());
    for (size_t i = 0; i < own.size(); ++i)
        CHECK((own[i] - stroke.points[i]).norm() < 1e-6);
}

TEST_CASE("the stroke history seen from the shot shows the strokes of other views too", "[shot]")
{
    const Character character = makeMannequin();
    const std::vector<Vec3> joints = worldPositions(character.skeleton, Pose::rest(character.skeleton));
    OrbitCamera side;
    side.setPreset(ViewPreset::Side);
    Keyframe key;
    Stroke stroke;
    stroke.camera = side.camera();
    stroke.viewport = {800, 600};
    stroke.points = {{380, 200}, {390, 300}, {400, 400}};
    key.strokes.push_back(stroke);
    const ShotCamera shot = shotFromView(OrbitCamera{}.camera(), {800, 600});

    CanvasOverlayInput in;
    in.character = &character;
    in.joints = joints;
    in.keyframe = &key;
    in.showLineOfAction = false;
    in.showHistory = true;
    in.camera = shot.camera;
    in.viewport = {800, 600};
    const size_t noShot = buildCanvasOverlay(in).size(); // no shot: a stroke shows in its own view only
    in.shot = &shot;
    const size_t fromShot = buildCanvasOverlay(in).size();
    CHECK(noShot == 0);
    CHECK(fromShot > 0);
    in.camera = OrbitCamera{}.camera();
    in.camera.eye.x() += 0.5; // another view than the shot: its own strokes only
    CHECK(buildCanvasOverlay(in).empty());
    in.camera = side.camera(); // the view the stroke was drawn in shows it as drawn
    CHECK(buildCanvasOverlay(in).size() == fromShot);
}
