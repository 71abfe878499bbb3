// Pins and the floor option through the Document, headless (issue 13, items 4 and 5): each edit
// is one undo step that undoes exactly; a stroke drawn on a pinned key records the pins.
#include <catch2/catch.hpp>

#include "../core/projectdiff.h"
#include "../support/stancepose.h"
#include "document.h"

#include "anim/keyframeops.h"
#include "anim/posedata.h"
#include "solve/strokehistory.h"
#include "math/camera.h"
#include "project/projectio.h"

#include <QSignalSpy>
#include <QUndoStack>

using namespace linea;

namespace {

/** A front-view head-to-left-hand C over the mannequin: an upper-body stroke. */
Stroke upperBodyStroke(const Character &c)
{
    const BodyLine *line = c.findBodyLine("head-left_hand");
    REQUIRE(line != nullptr);
    Pose pose = Pose::rest(c.skeleton);
    for (size_t i = 1; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = Quat(Eigen::AngleAxisd(0.15, Vec3::UnitZ()));
    const auto world = worldPositions(c.skeleton, pose);
    Stroke s;
    s.bodyLine = "head-left_hand";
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

Vec3 jointAt(const Document &d, const std::string &joint)
{
    const Skeleton &s = d.character()->skeleton;
    return worldPositions(s, d.poseAt(d.currentFrame()))[s.find(joint)];
}

} // namespace

TEST_CASE("pinning a joint keeps it where it is on the keyframe, one undo step, pinning it again unpins", "[pins]")
{
    Document d;
    d.setCharacter(makeMannequin());
    REQUIRE(d.addKeyframe(0).isEmpty());
    d.undoStack()->clear();
    const Project before = d.project();

    REQUIRE(d.togglePin("RightHand").isEmpty());
    CHECK(d.undoStack()->count() == 1);
    CHECK(d.undoStack()->undoText() == "Pin RightHand");
    REQUIRE(d.currentPins().size() == 1);
    CHECK(d.currentPins()[0].joint == "RightHand");
    CHECK((d.currentPins()[0].position - jointAt(d, "RightHand")).norm() < 1e-12);
    const Project pinned = d.project();

    REQUIRE(d.togglePin("RightHand").isEmpty());
    CHECK(d.currentPins().empty());
    CHECK(d.undoStack()->undoText() == "Unpin RightHand");
    d.undoStack()->undo();
    CHECK(test::diffProjects(d.project(), pinned) == "");
    d.undoStack()->undo();
    CHECK(test::diffProjects(d.project(), before) == "");
    d.undoStack()->redo();
    CHECK(test::diffProjects(d.project(), pinned) == "");

    CHECK(d.togglePin("NoSuchJoint") == "The character has no joint NoSuchJoint.");
    CHECK(d.undoStack()->count() == 2);
}

TEST_CASE("a pin on a frame without a keyframe adds one at the sequence's pose there, undo removes it", "[pins]")
{
    Document d;
    d.setCharacter(makeMannequin());
    d.setCurrentFrame(7);
    REQUIRE(d.togglePin("LeftFoot").isEmpty());
    REQUIRE(keyframeAt(d.project(), 7) != nullptr);
    CHECK(keyframeAt(d.project(), 7)->pose.has_value());
    CHECK(keyframeAt(d.project(), 7)->pins.size() == 1);
    // The rest pose stands on the floor: the new key plants both feet (for the foot lock).
    CHECK(keyframeAt(d.project(), 7)->contacts.size() >= 2);
    d.undoStack()->undo();
    CHECK(d.project().keyframes.empty());
}

TEST_CASE("a stroke drawn on a pinned keyframe records the pins, in the project and in its file", "[pins]")
{
    Document d;
    d.setCharacter(makeMannequin());
    REQUIRE(d.togglePin("RightFoot").isEmpty());
    REQUIRE(d.togglePin("RightHand").isEmpty());
    const std::vector<JointPin> pins = d.currentPins();
    REQUIRE(d.addStroke(upperBodyStroke(*d.character())).isEmpty());
    const Keyframe &key = d.project().keyframes.at(0);
    REQUIRE(key.strokes.size() == 1);
    CHECK(key.strokes[0].pins == pins);
    CHECK(key.pins == pins); // they stay on the key for the next stroke
    // Its contacts are the solved pose's (the feet on the floor there, and what the solve planted).
    REQUIRE(key.pose);
    CHECK(key.contacts == solvedContacts(*d.character(), toPose(d.character()->skeleton, *key.pose),
                                         key.strokes[0].result->contacts));
    const auto back = parseProject(serializeProject(d.project()));
    REQUIRE(back.ok());
    CHECK(back->keyframes[0].strokes[0].pins == pins);
    // Undo of the stroke leaves the pins; undo of the pins leaves nothing.
    d.undoStack()->undo();
    CHECK(d.project().keyframes.at(0).strokes.empty());
    CHECK(d.currentPins() == pins);
}

TEST_CASE("the floor option is undoable and a no-op change pushes nothing", "[pins]")
{
    Document d;
    d.setCharacter(makeMannequin());
    QSignalSpy changed(&d, &Document::floorChanged);
    CHECK(d.project().floor);
    CHECK(d.setFloorLimit(true).isEmpty());
    CHECK(d.undoStack()->count() == 0);
    REQUIRE(d.setFloorLimit(false).isEmpty());
    CHECK_FALSE(d.project().floor);
    CHECK(d.undoStack()->count() == 1);
    CHECK(changed.count() == 1);
    d.undoStack()->undo();
    CHECK(d.project().floor);
    CHECK(changed.count() == 2);
    CHECK(changed.last().at(0).toBool());
}

TEST_CASE("the document's sequence locks feet planted in two neighbouring keys", "[pins]")
{
    Document d;
    d.setCharacter(makeMannequin());
    const Character &c = *d.character();
    Project p = test::restThenStance(c, kMannequinSpec);
    p.keyframes[0].contacts = plantedContacts(c, Pose::rest(c.skeleton), kContactTolerance);
    p.keyframes[1].contacts = plantedContacts(c, toPose(c.skeleton, *p.keyframes[1].pose), kContactTolerance);
    d.resetProject(p, makeMannequin(), QString());
    REQUIRE(d.limbLocks().size() == 2);
    const Skeleton &s = d.character()->skeleton;
    const int foot = s.find("LeftFoot");
    const Vec3 planted = worldPositions(s, d.poseAt(0))[foot];
    for (int f = 1; f < 24; ++f)
        CHECK((worldPositions(s, d.poseAt(f))[foot] - planted).norm() < 1e-9);
}

TEST_CASE("a stroke that leaves the legs alone writes both feet as the key's contacts", "[pins]")
{
    Document d;
    d.setCharacter(makeMannequin());
    REQUIRE(d.addKeyframe(0).isEmpty());
    Stroke arm = upperBodyStroke(*d.character());
    arm.kind = StrokeKind::Secondary; // keeps the spine and the root: the feet stay on the floor
    REQUIRE(d.addStroke(arm).isEmpty());
    const Keyframe &key = d.project().keyframes.at(0);
    REQUIRE(key.strokes.size() == 1);
    for (const char *joint : {"LeftFoot", "RightFoot"}) {
        INFO(joint);
        CHECK(std::any_of(key.contacts.begin(), key.contacts.end(), [&](const JointPin &c) { return c.joint == joint; }));
    }
}
