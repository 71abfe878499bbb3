// The "character changed" undo command, headless: redo, undo, redo again, compare the project.
#include <catch2/catch.hpp>

#include "../core/projectdiff.h"
#include "commands/changecharactercommand.h"
#include "document.h"
#include "view/orbitcamera.h"
#include "view/scenegeometry.h"
#include "view/shotcamera.h"

#include "anim/characterchange.h"

#include "math/camera.h"

#include <QSignalSpy>
#include <QUndoStack>

using namespace linea;

namespace {

const std::string kCmu = std::string(LINEA_ASSIMP_MODELS) + "/BVH/01_01.bvh";
const std::string kTwoChains = std::string(LINEA_ASSIMP_MODELS) + "/FBX/animation_with_skeleton.fbx";

Character load(const std::string &spec, const std::map<std::string, std::string> &override_ = {})
{
    Expected<Character> c = loadCharacter(spec, {}, override_);
    INFO(spec << ": " << (c ? std::string() : c.message()));
    REQUIRE(c.ok());
    return std::move(c.value());
}

/** A stroke along a body line of the document's character, seen from the front, bent sideways. */
Stroke bentStroke(const Document &document, const std::string &lineId, double bend,
                  const std::string &requested = "auto")
{
    const Character &c = *document.character();
    const BodyLine *line = c.findBodyLine(lineId);
    REQUIRE(line != nullptr);
    OrbitCamera orbit;
    orbit.setPreset(ViewPreset::Front);
    Stroke stroke;
    stroke.viewport = Viewport{800, 600};
    orbit.frame(characterBounds(c, document.pose()), stroke.viewport);
    stroke.camera = orbit.camera();
    stroke.bodyLine = requested;
    Pose pose = Pose::rest(c.skeleton);
    for (size_t i = 1; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = Quat(Eigen::AngleAxisd(bend, Vec3::UnitZ()));
    const auto world = worldPositions(c.skeleton, pose);
    for (size_t i = 0; i + 1 < line->joints.size(); ++i)
        for (int k = 0; k < 5; ++k)
            stroke.points.push_back(projectToPixels(
                stroke.camera, stroke.viewport,
                world[line->joints[i]] + (world[line->joints[i + 1]] - world[line->joints[i]]) * (k / 5.0)));
    return stroke;
}

/** The mannequin with strokes on frames 0 and 12. */
void drawTwoKeyframes(Document &document)
{
    document.setCharacter(makeMannequin());
    REQUIRE(document.addStroke(bentStroke(document, "head-left_foot", 0.12)).isEmpty());
    document.setCurrentFrame(12);
    REQUIRE(document.addStroke(bentStroke(document, "head-right_foot", -0.1)).isEmpty());
    REQUIRE(document.project().keyframes.size() == 2);
}

} // namespace

TEST_CASE("changing the character re-solves every keyframe, and undo and redo restore each side exactly", "[panels]")
{
    Document document;
    drawTwoKeyframes(document);
    const Project before = document.project();
    const int mannequinJoints = document.character()->skeleton.size();

    QString error;
    auto command = ChangeCharacterCommand::create(&document, load(kCmu), {}, &error);
    INFO(error.toStdString());
    REQUIRE(command);
    QSignalSpy characterSpy(&document, &Document::characterChanged);
    document.undoStack()->push(command.release());
    CHECK(characterSpy.count() == 1);
    CHECK(document.undoStack()->text(document.undoStack()->count() - 1) == QStringLiteral("Change Character"));

    const Project after = document.project();
    CHECK(after.character == kCmu);
    CHECK(document.character()->spec == kCmu);
    CHECK(document.character()->skeleton.names[0] == "Hips");
    REQUIRE(after.keyframes.size() == 2);
    for (const Keyframe &key : after.keyframes) {
        REQUIRE(key.strokes.size() == 1);
        REQUIRE(key.strokes[0].result);
        CHECK(document.character()->findBodyLine(key.strokes[0].result->bodyLine) != nullptr);
        REQUIRE(key.pose);
        CHECK(key.pose->rotations.count("Hips") == 1); // a pose of the new rig, not the mannequin's
    }
    CHECK(document.pose().rotations.size() == size_t(document.character()->skeleton.size()));

    document.undoStack()->undo();
    CHECK(test::diffProjects(before, document.project()) == "");
    CHECK(document.character()->spec == kMannequinSpec);
    CHECK(document.character()->skeleton.size() == mannequinJoints);
    CHECK(characterSpy.count() == 2);

    document.undoStack()->redo();
    CHECK(test::diffProjects(after, document.project()) == "");
    CHECK(document.character()->spec == kCmu);
}

TEST_CASE("the humanoid override goes into the project and undo takes it back", "[panels]")
{
    Document document;
    drawTwoKeyframes(document);
    const std::map<std::string, std::string> override_{{"left_hand", "LeftFingerBase"}};
    QString error;
    auto command = ChangeCharacterCommand::create(&document, load(kCmu, override_), override_, &error);
    INFO(error.toStdString());
    REQUIRE(command);
    document.undoStack()->push(command.release());
    CHECK(document.project().humanoid == override_);
    const Character &c = *document.character();
    CHECK(c.skeleton.names[c.humanoid->joint(Extremity::LeftHand)] == "LeftFingerBase");
    document.undoStack()->undo();
    CHECK(document.project().humanoid.empty());
    document.undoStack()->redo();
    CHECK(document.project().humanoid == override_);
}

TEST_CASE("a character the strokes do not solve on is refused and changes nothing", "[panels]")
{
    Document document;
    document.setCharacter(makeMannequin());
    // A stroke that asks for a humanoid line: the two-chain FBX rig has no such line.
    REQUIRE(document.addStroke(bentStroke(document, "head-left_hand", 0.1, "head-left_hand")).isEmpty());
    const Project before = document.project();
    QString error;
    auto command = ChangeCharacterCommand::create(&document, load(kTwoChains), {}, &error);
    CHECK_FALSE(command);
    CHECK_FALSE(error.isEmpty());
    CHECK(test::diffProjects(before, document.project()) == "");
    CHECK(document.character()->spec == kMannequinSpec);
    CHECK(document.undoStack()->count() == 1);
}

TEST_CASE("a project without strokes takes a non-humanoid rig, and undo brings the mannequin back", "[panels]")
{
    Document document;
    document.setCharacter(makeMannequin());
    const Project before = document.project();
    QString error;
    auto command = ChangeCharacterCommand::create(&document, load(kTwoChains), {}, &error);
    REQUIRE(command);
    document.undoStack()->push(command.release());
    CHECK_FALSE(document.character()->humanoid);
    CHECK(document.project().character == kTwoChains);
    document.undoStack()->undo();
    CHECK(test::diffProjects(before, document.project()) == "");
    CHECK(document.character()->humanoid);
}

TEST_CASE("a change to a rig of another size scales the shot camera in the same undo step", "[panels][shot]")
{
    Document document;
    drawTwoKeyframes(document);
    OrbitCamera orbit;
    orbit.frame(characterBounds(*document.character(), document.pose()), Viewport{1280, 720});
    REQUIRE(document.setShotCamera(shotFromView(orbit.camera(), {1280, 720})).isEmpty());
    const Project before = document.project();
    const int steps = document.undoStack()->count();

    QString error;
    Character cmu = load(kCmu);
    Project expected = before; // what core's change does to it
    REQUIRE(changeCharacter(expected, document.character(), cmu, cmu.spec).ok());
    auto command = ChangeCharacterCommand::create(&document, std::move(cmu), {}, &error);
    INFO(error.toStdString());
    REQUIRE(command);
    QSignalSpy shotSpy(&document, &Document::shotCameraChanged);
    document.undoStack()->push(command.release());
    CHECK(document.undoStack()->count() == steps + 1);
    REQUIRE(document.project().shotCamera);
    CHECK(document.project().shotCamera->camera.eye == expected.shotCamera->camera.eye);
    CHECK(document.project().shotCamera->camera.target == expected.shotCamera->camera.target);
    CHECK_FALSE(document.project().shotCamera->camera.eye == before.shotCamera->camera.eye);
    CHECK(shotSpy.count() == 1);
    const Project after = document.project();

    document.undoStack()->undo(); // one step takes back the character and the shot camera
    CHECK(test::diffProjects(before, document.project()) == "");
    CHECK(shotSpy.count() == 2);
    document.undoStack()->redo();
    CHECK(test::diffProjects(after, document.project()) == "");
}
