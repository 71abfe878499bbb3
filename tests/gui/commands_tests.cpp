// The undo commands, headless (as Krita tests keyframe undo): each is redone, undone and redone
// again and the project compared field by field; drags merge into one step; refused edits push
// nothing.
#include <catch2/catch.hpp>

#include "../core/projectdiff.h"
#include "document.h"

#include "anim/keyframeops.h"
#include "anim/posedata.h"
#include "math/camera.h"

#include <QSignalSpy>
#include <QUndoStack>

#include <functional>

using namespace linea;

namespace {

/** A front-view stroke through the mannequin's lineId, bent by bend radians at every joint. */
Stroke strokeThrough(const Character &c, const std::string &lineId, double bend)
{
    const BodyLine *line = c.findBodyLine(lineId);
    REQUIRE(line != nullptr);
    Pose pose = Pose::rest(c.skeleton);
    for (size_t i = 1; i + 1 < line->joints.size(); ++i)
        pose.rotations[line->joints[i]] = Quat(Eigen::AngleAxisd(bend, Vec3::UnitZ()));
    const auto world = worldPositions(c.skeleton, pose);
    Stroke s;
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

/** A mannequin document with keyframes at 0 (two strokes), 10 (one stroke) and 20 (step, no stroke). */
struct Posed {
    Document document;
    Posed()
    {
        document.setCharacter(makeMannequin());
        const Character &c = *document.character();
        REQUIRE(document.addStroke(strokeThrough(c, "head-left_foot", 0.12)).isEmpty());
        REQUIRE(document.addStroke(strokeThrough(c, "left_hand-right_hand", -0.2)).isEmpty());
        document.setCurrentFrame(10);
        REQUIRE(document.addStroke(strokeThrough(c, "head-right_foot", -0.1)).isEmpty());
        REQUIRE(document.addKeyframe(20).isEmpty());
        REQUIRE(document.setInterpolation({20}, Interpolation::Step).isEmpty());
        document.undoStack()->clear();
        document.setCurrentFrame(0);
    }
    const Project &project() const { return document.project(); }
};

/** Runs edit (one undo step), then undo, redo, undo, redo, comparing the project each time. */
void requireUndoRoundTrip(Document &document, const std::function<QString()> &edit)
{
    const Project before = document.project();
    const int steps = document.undoStack()->count();
    REQUIRE(edit().isEmpty());
    REQUIRE(document.undoStack()->count() == steps + 1);
    const Project after = document.project();
    REQUIRE(test::diffProjects(before, after) != ""); // the edit changed something
    document.undoStack()->undo();
    REQUIRE(test::diffProjects(document.project(), before) == "");
    document.undoStack()->redo();
    REQUIRE(test::diffProjects(document.project(), after) == "");
    document.undoStack()->undo();
    REQUIRE(test::diffProjects(document.project(), before) == "");
    document.undoStack()->redo();
    REQUIRE(test::diffProjects(document.project(), after) == "");
}

/** An edit core refuses: the message comes back, the project and the undo stack stay as they were. */
void requireRefused(Document &document, const std::function<QString()> &edit)
{
    const Project before = document.project();
    const int steps = document.undoStack()->count();
    const QString message = edit();
    INFO("message: " << message.toStdString());
    REQUIRE_FALSE(message.isEmpty());
    REQUIRE(document.undoStack()->count() == steps);
    REQUIRE(test::diffProjects(document.project(), before) == "");
}

} // namespace

TEST_CASE("removing the last stroke replays the others and undoes exactly", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    const PoseData twoStrokes = *posed.project().keyframes[0].pose;
    requireUndoRoundTrip(d, [&] { return d.removeLastStroke(); });
    REQUIRE(posed.project().keyframes[0].strokes.size() == 1);
    CHECK(test::diffPose(*posed.project().keyframes[0].pose, twoStrokes, "pose") != ""); // really replayed
    d.setCurrentFrame(20);
    requireRefused(d, [&] { return d.removeLastStroke(); }); // the key at 20 has no stroke
    d.setCurrentFrame(5);
    requireRefused(d, [&] { return d.removeLastStroke(); }); // no keyframe at 5
}

TEST_CASE("adding a keyframe keys the pose the sequence had there", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    d.setCurrentFrame(5);
    const Pose between = d.pose();
    requireUndoRoundTrip(d, [&] { return d.addKeyframe(5); });
    const Keyframe *key = keyframeAt(posed.project(), 5);
    REQUIRE(key);
    REQUIRE(key->pose);
    const Pose keyed = toPose(d.character()->skeleton, *key->pose);
    CHECK((keyed.root - between.root).norm() < 1e-9);
    requireRefused(d, [&] { return d.addKeyframe(10); });  // taken
    requireRefused(d, [&] { return d.addKeyframe(48); });  // past the end
}

TEST_CASE("removing keyframes removes all or none and undo brings back their strokes", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    requireUndoRoundTrip(d, [&] { return d.removeKeyframes({0, 20}); });
    REQUIRE(posed.project().keyframes.size() == 1);
    requireRefused(d, [&] { return d.removeKeyframes({10, 11}); }); // 11 has no key: 10 stays too
}

TEST_CASE("moving keyframes retimes them together, in either direction", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    requireUndoRoundTrip(d, [&] { return d.moveKeyframes({0, 10}, 5); });
    CHECK(findKeyframe(posed.project(), 5) == 0);
    CHECK(findKeyframe(posed.project(), 15) == 1);
    requireUndoRoundTrip(d, [&] { return d.moveKeyframes({5, 15}, 10); }); // 15 -> 25 first, then 5 -> 15
    CHECK(findKeyframe(posed.project(), 25) == 2);
    requireUndoRoundTrip(d, [&] { return d.moveKeyframes({15, 20, 25}, -15); });
    CHECK(posed.project().keyframes.front().frame == 0);
    requireRefused(d, [&] { return d.moveKeyframes({0}, 5); });  // onto the key at 5
    requireRefused(d, [&] { return d.moveKeyframes({0, 5}, -1); }); // out of range: neither moves
}

TEST_CASE("a key drag is one undo step, and a drag back to the start is none", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    const Project before = posed.project();
    const int drag = d.newDragId();
    for (int step = 0; step < 6; ++step) // 10 -> 16, one frame a mouse move
        REQUIRE(d.moveKeyframes({10 + step}, 1, drag).isEmpty());
    REQUIRE_FALSE(d.moveKeyframes({16}, 4, drag).isEmpty()); // onto 20: refused, the drag goes on
    REQUIRE(d.moveKeyframes({16}, 1, drag).isEmpty());
    CHECK(d.undoStack()->count() == 1);
    CHECK(findKeyframe(posed.project(), 17) == 1);
    d.undoStack()->undo();
    CHECK(test::diffProjects(posed.project(), before) == "");
    d.undoStack()->redo();
    CHECK(findKeyframe(posed.project(), 17) == 1);

    const int second = d.newDragId(); // a new drag is a new step
    REQUIRE(d.moveKeyframes({17}, -2, second).isEmpty());
    CHECK(d.undoStack()->count() == 2);
    REQUIRE(d.moveKeyframes({15}, 2, second).isEmpty()); // and back: the step disappears
    CHECK(d.undoStack()->count() == 1);
    CHECK(findKeyframe(posed.project(), 17) == 1);
}

TEST_CASE("moves signal each key's new frame", "[commands]")
{
    Posed posed;
    QSignalSpy moved(&posed.document, &Document::keyframeMoved);
    REQUIRE_FALSE(posed.document.moveKeyframes({0, 10}, 10).isEmpty()); // 10 -> 20 is taken: refused
    CHECK(moved.count() == 0);
    REQUIRE(posed.document.moveKeyframes({0, 10}, 1).isEmpty());
    REQUIRE(moved.count() == 2);
    CHECK(moved.at(0).at(0).toInt() == 10); // the later key moves first when moving right
    CHECK(moved.at(0).at(1).toInt() == 11);
}

TEST_CASE("duplicating a keyframe copies its strokes to a free frame", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    requireUndoRoundTrip(d, [&] { return d.duplicateKeyframe(0, 30); });
    const Keyframe *copy = keyframeAt(posed.project(), 30);
    REQUIRE(copy);
    CHECK(copy->strokes.size() == 2);
    requireRefused(d, [&] { return d.duplicateKeyframe(0, 10); }); // taken
    requireRefused(d, [&] { return d.duplicateKeyframe(3, 4); });  // no source
}

TEST_CASE("interpolation changes are undone per keyframe", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    requireUndoRoundTrip(d, [&] { return d.setInterpolation({0, 10, 20}, Interpolation::Linear); });
    d.undoStack()->undo();
    CHECK(posed.project().keyframes[2].interpolation == Interpolation::Step); // each got its own back
    CHECK(posed.project().keyframes[0].interpolation == Interpolation::Smooth);
    requireRefused(d, [&] { return d.setInterpolation({0, 7}, Interpolation::Step); });
    const int steps = d.undoStack()->count();
    CHECK(d.setInterpolation({20}, Interpolation::Step).isEmpty()); // already so: no step
    CHECK(d.undoStack()->count() == steps);
}

TEST_CASE("sequence length and fps are undoable, and spin box steps merge", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    requireUndoRoundTrip(d, [&] { return d.setSequenceLength(100); });
    requireUndoRoundTrip(d, [&] { return d.setFps(30); });
    const int steps = d.undoStack()->count();
    for (int length = 101; length <= 110; ++length)
        REQUIRE(d.setSequenceLength(length).isEmpty());
    CHECK(d.undoStack()->count() == steps + 1);
    d.undoStack()->undo();
    CHECK(posed.project().length == 100);
    requireRefused(d, [&] { return d.setSequenceLength(15); }); // would cut the key at 20 off
    requireRefused(d, [&] { return d.setFps(0); });
    requireRefused(d, [&] { return d.setSequenceLength(0); });
}

TEST_CASE("a shorter sequence keeps the current frame inside it", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    d.setCurrentFrame(40);
    REQUIRE(d.setSequenceLength(30).isEmpty());
    CHECK(d.currentFrame() == 29);
}

TEST_CASE("scrubbing samples the cached sequence and an edit rebakes it", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    auto difference = [](const Pose &a, const Pose &b) {
        double d = (a.root - b.root).norm();
        for (size_t j = 0; j < a.rotations.size(); ++j)
            d = std::max(d, 1.0 - std::abs(a.rotations[j].dot(b.rotations[j])));
        return d;
    };
    d.setCurrentFrame(5);
    const Pose between = d.pose();
    REQUIRE(d.setInterpolation({0}, Interpolation::Step).isEmpty()); // 0..10 now holds key 0
    const Pose held = d.pose();
    d.setCurrentFrame(0);
    CHECK(difference(held, d.pose()) < 1e-12);
    CHECK(difference(held, between) > 1e-4);
    d.undoStack()->undo(); // and back to the smooth in-between
    d.setCurrentFrame(5);
    CHECK(difference(d.pose(), between) < 1e-12);
}

TEST_CASE("a refused edit after an undo keeps what can be redone", "[commands]")
{
    Posed posed;
    Document &d = posed.document;
    REQUIRE(d.moveKeyframes({20}, 5).isEmpty());
    d.undoStack()->undo();
    REQUIRE(d.undoStack()->canRedo());
    REQUIRE_FALSE(d.moveKeyframes({0}, 10).isEmpty()); // onto the key at 10
    CHECK(d.undoStack()->canRedo());
    d.undoStack()->redo();
    CHECK(findKeyframe(posed.project(), 25) == 2);
}
