// Posing on the canvas as the paper describes it: depth edits from a side view survive, secondary
// lines keep the spine, the pose is shown converging, strokes come from the tool and the tablet.
#include "canvas_testutil.h"

#include "canvas/sketchtool.h"

#include <QPointingDevice>
#include <QTabletEvent>
#include <QUndoStack>

#include <cmath>

using namespace linea;
using namespace linea::test;

namespace {

std::vector<Vec3> joints(const CanvasFixture &f)
{
    return worldPositions(f.document.character()->skeleton, f.document.pose());
}

double maxDepthChange(const std::vector<Vec3> &a, const std::vector<Vec3> &b)
{
    double d = 0;
    for (size_t i = 0; i < a.size(); ++i)
        d = std::max(d, std::abs(a[i].z() - b[i].z()));
    return d;
}

} // namespace

TEST_CASE("a side-view edit of depth survives a later stroke drawn from the front", "[canvas]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    drawThrough(f.canvas, bentLine(f, "head-left_foot", Vec3::UnitZ(), 0.10));
    const auto front1 = joints(f);

    f.view(ViewPreset::Side); // the body now bends forward: depth, invisible from the front
    drawThrough(f.canvas, bentLine(f, "head-left_foot", Vec3::UnitX(), 0.18));
    const auto side = joints(f);
    const double depthEdit = maxDepthChange(front1, side);
    INFO("depth moved by the side stroke: " << depthEdit);
    REQUIRE(depthEdit > 0.05);

    f.view(ViewPreset::Front);
    drawThrough(f.canvas, bentLine(f, "head-left_foot", Vec3::UnitZ(), -0.08));
    const auto front2 = joints(f);
    REQUIRE(f.document.project().keyframes.at(0).strokes.size() == 3);
    // §5: a front stroke turns joints about the view axis z, so every joint keeps its depth; but
    // for the joint limits (issue 27): a knee the stroke bends sideways past its range bends
    // forwards instead, in depth (2.9 cm here, 6 % of the side stroke's edit; 2 % before them).
    CHECK(maxDepthChange(side, front2) < 0.1 * depthEdit);
    CHECK(maxDepthChange(front1, front2) > 0.9 * depthEdit);
}

TEST_CASE("a secondary line after a line of action leaves the spine and the root unchanged", "[canvas]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    drawThrough(f.canvas, bentLine(f, "head-left_foot", Vec3::UnitZ(), 0.12));
    const Pose afterPrimary = f.document.pose();
    const Skeleton &sk = f.document.character()->skeleton;

    // Raise the right arm with Shift held: a secondary line.
    drawThrough(f.canvas, bentLine(f, "head-right_hand", Vec3::UnitZ(), 0.35, 3), Qt::ShiftModifier);
    const Keyframe &key = f.document.project().keyframes.at(0);
    REQUIRE(key.strokes.size() == 2);
    REQUIRE(key.strokes[1].kind == StrokeKind::Secondary);
    const Pose after = f.document.pose();
    CHECK((after.root - afterPrimary.root).norm() < 1e-9);
    for (const char *name : {"Hips", "Spine", "Spine1", "Neck", "Head"}) {
        INFO(name);
        const int j = sk.find(name);
        REQUIRE(j >= 0);
        CHECK(after.rotations[j].angularDistance(afterPrimary.rotations[j]) < 1e-9);
    }
    double moved = 0;
    const auto a = worldPositions(sk, afterPrimary), b = worldPositions(sk, after);
    for (size_t i = 0; i < a.size(); ++i)
        moved = std::max(moved, (a[i] - b[i]).norm());
    CHECK(moved > 0.03); // and the arm did move
}

TEST_CASE("after release the pose is shown converging, then rests on the document's pose", "[canvas]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    drawThrough(f.canvas, bentLine(f, "head-left_foot", Vec3::UnitZ(), 0.15));
    REQUIRE(f.canvas.solveAnimationFrames() > 2); // start, iterations, final
    const QImage during = f.grab();
    waitMs(450);
    // Settled: two grabs in a row agree (a loaded machine runs the animation's and the still
    // frame's antialiasing timers late, so allow up to 2 s more).
    QImage after = f.grab(), later = f.grab();
    for (int i = 0; i < 40 && later != after; ++i) {
        waitMs(50);
        after = later;
        later = f.grab();
    }
    CHECK(after == later);
    CHECK(during != after); // it was moving
    CHECK(f.document.undoStack()->count() == 1);
}

TEST_CASE("a live preview solves while a stroke is drawn", "[canvas]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    const std::vector<Vec2> points = bentLine(f, "head-left_foot", Vec3::UnitZ(), 0.15);
    sendMouse(f.canvas, QEvent::MouseButtonPress, QPointF(points[0].x(), points[0].y()), Qt::LeftButton,
              Qt::LeftButton);
    for (size_t i = 1; i < points.size(); ++i) {
        sendMouse(f.canvas, QEvent::MouseMove, QPointF(points[i].x(), points[i].y()), Qt::NoButton, Qt::LeftButton);
        waitMs(40);
    }
    CHECK(f.canvas.previewCount() >= 1);
    CHECK(f.document.project().keyframes.empty()); // a preview is not an edit
    sendMouse(f.canvas, QEvent::MouseButtonRelease, QPointF(points.back().x(), points.back().y()), Qt::LeftButton,
              Qt::NoButton);
    CHECK(f.document.project().keyframes.size() == 1);
}

TEST_CASE("strokes use the tool's body line and secondary mode", "[canvas]")
{
    CanvasFixture f(makeMannequin());
    SketchTool tool;
    f.canvas.setSketchTool(&tool);
    f.view(ViewPreset::Front);
    tool.setBodyLine(QStringLiteral("head-right_foot"));
    drawThrough(f.canvas, bentLine(f, "head-left_foot", Vec3::UnitZ(), 0.12));
    const Keyframe &key = f.document.project().keyframes.at(0);
    REQUIRE(key.strokes.size() == 1);
    CHECK(key.strokes[0].bodyLine == "head-right_foot");
    REQUIRE(key.strokes[0].result);
    CHECK(key.strokes[0].result->bodyLine == "head-right_foot");
    tool.setBodyLine(QStringLiteral("auto"));
    tool.setSecondary(true);
    drawThrough(f.canvas, bentLine(f, "head-left_hand", Vec3::UnitZ(), 0.3, 3));
    REQUIRE(f.document.project().keyframes.at(0).strokes.size() == 2);
    CHECK(f.document.project().keyframes.at(0).strokes[1].kind == StrokeKind::Secondary);
}

TEST_CASE("a tablet stroke is drawn with its pressure as width and solved on release", "[canvas]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    const QPointingDevice pen(QStringLiteral("test pen"), 4242, QInputDevice::DeviceType::Stylus,
                              QPointingDevice::PointerType::Pen,
                              QInputDevice::Capability::Position | QInputDevice::Capability::Pressure, 1, 3);
    const std::vector<Vec2> points = bentLine(f, "head-left_foot", Vec3::UnitZ(), 0.12);
    const auto send = [&](QEvent::Type type, const Vec2 &p, double pressure, Qt::MouseButtons buttons) {
        const QPointF at(p.x(), p.y());
        QTabletEvent e(type, &pen, at, f.canvas.mapToGlobal(at), pressure, 0, 0, 0, 0, 0, Qt::NoModifier,
                       Qt::LeftButton, buttons);
        QCoreApplication::sendEvent(&f.canvas, &e);
    };
    send(QEvent::TabletPress, points[0], 0.1, Qt::LeftButton);
    for (size_t i = 1; i < points.size(); ++i)
        send(QEvent::TabletMove, points[i], 0.1 + 0.9 * double(i) / double(points.size() - 1), Qt::LeftButton);
    const std::vector<double> widths = f.canvas.strokeWidths();
    REQUIRE(widths.size() == points.size());
    CHECK(widths.back() > widths.front() * 3);
    send(QEvent::TabletRelease, points.back(), 0.0, Qt::NoButton);
    CHECK(f.canvas.strokePoints().empty());
    REQUIRE(f.document.project().keyframes.size() == 1);
    CHECK(f.document.project().keyframes[0].strokes.size() == 1);
}

TEST_CASE("a stroke from the shoulder out poses the arm alone, and a limb picked by name poses that limb", "[canvas]")
{
    CanvasFixture f(makeMannequin());
    SketchTool tool;
    f.canvas.setSketchTool(&tool);
    f.view(ViewPreset::Front);
    const Skeleton &sk = f.document.character()->skeleton;
    const Pose rest = f.document.pose();
    drawThrough(f.canvas, bentLine(f, "left_arm", Vec3::UnitZ(), 0.5));
    const Keyframe &key = f.document.project().keyframes.at(0);
    REQUIRE(key.strokes.size() == 1);
    REQUIRE(key.strokes[0].result);
    CHECK(key.strokes[0].result->bodyLine == "left_arm");
    const Pose afterArm = f.document.pose();
    CHECK((afterArm.root - rest.root).norm() < 1e-12);
    for (const char *name : {"Hips", "Spine", "Spine1", "Neck", "Head", "LeftShoulder", "RightArm", "LeftUpLeg"}) {
        INFO(name);
        const int j = sk.find(name);
        REQUIRE(j >= 0);
        CHECK(afterArm.rotations[j].angularDistance(rest.rotations[j]) < 1e-9);
    }
    const int hand = sk.find("LeftHand");
    CHECK((worldPositions(sk, afterArm)[hand] - worldPositions(sk, rest)[hand]).norm() > 0.05);

    tool.setBodyLine(QStringLiteral("right_leg"));
    drawThrough(f.canvas, bentLine(f, "right_leg", Vec3::UnitZ(), 0.3));
    REQUIRE(f.document.project().keyframes.at(0).strokes.size() == 2);
    CHECK(f.document.project().keyframes.at(0).strokes[1].result->bodyLine == "right_leg");
    CHECK((f.document.pose().root - rest.root).norm() < 1e-12);
    f.document.undoStack()->undo();
    f.document.undoStack()->undo();
    CHECK(f.document.project().keyframes.empty());
}
