// Pins on the shown canvas (issue 13, "Pins"): Ctrl + click on a joint or P over it pins it on the
// current keyframe with a visible marker, as one undo step; a stroke drawn then records the pin.
#include "canvas_testutil.h"

#include "anim/keyframeops.h"

#include <QCursor>
#include <QUndoStack>

using namespace linea;
using namespace linea::test;

namespace {

QPointF jointPixel(const CanvasFixture &f, const std::string &joint)
{
    const Skeleton &s = f.document.character()->skeleton;
    const Vec2 p = projectToPixels(f.canvas.camera(), f.canvas.viewport(),
                                   worldPositions(s, f.document.pose())[s.find(joint)]);
    return {p.x(), p.y()};
}

void ctrlClick(QWidget &w, QPointF at)
{
    sendMouse(w, QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton, Qt::ControlModifier);
    sendMouse(w, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, Qt::ControlModifier);
    sendMouse(w, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, Qt::ControlModifier);
}

/** The pin marker's pink (overlaycolors::kPin): strong red, little green. */
bool isPinPink(QRgb p)
{
    return qRed(p) > 170 && qGreen(p) < 90 && qBlue(p) > 50 && qBlue(p) < 160;
}

int pinkAround(const QImage &image, QPointF at, int radius = 12)
{
    int n = 0;
    for (int y = int(at.y()) - radius; y <= int(at.y()) + radius; ++y)
        for (int x = int(at.x()) - radius; x <= int(at.x()) + radius; ++x)
            n += image.rect().contains(x, y) && isPinPink(image.pixel(x, y));
    return n;
}

std::vector<std::string> pinnedJoints(const Document &d)
{
    std::vector<std::string> names;
    for (const JointPin &pin : d.currentPins())
        names.push_back(pin.joint);
    return names;
}

} // namespace

TEST_CASE("Ctrl + click on a joint pins it with a marker, one undo step, P over it unpins it", "[pins]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    const Skeleton &s = f.document.character()->skeleton;
    const QPointF hand = jointPixel(f, "RightHand");
    REQUIRE(f.canvas.jointAt(hand) == s.find("RightHand"));
    CHECK(f.canvas.jointAt(QPointF(5, 5)) == -1);
    sendMouse(f.canvas, QEvent::MouseMove, hand + QPointF(4, 3), Qt::NoButton, Qt::NoButton);
    CHECK(f.canvas.hoveredJoint() == s.find("RightHand"));
    sendMouse(f.canvas, QEvent::MouseMove, QPointF(5, 5), Qt::NoButton, Qt::NoButton);
    CHECK(f.canvas.hoveredJoint() == -1);
    const int pinkBefore = pinkAround(f.grab(), hand);

    ctrlClick(f.canvas, hand + QPointF(3, -2));
    CHECK(pinnedJoints(f.document) == std::vector<std::string>{"RightHand"});
    CHECK(f.document.undoStack()->count() == 1);
    CHECK(f.document.undoStack()->undoText() == "Pin RightHand");
    REQUIRE(f.document.project().keyframes.size() == 1); // the click keyed the frame
    CHECK(f.document.project().keyframes[0].strokes.empty());
    sendMouse(f.canvas, QEvent::MouseMove, QPointF(5, 5), Qt::NoButton, Qt::NoButton); // no hover ring
    const int pinkPinned = pinkAround(f.grab(), hand);
    INFO("pin-pink pixels around the hand: " << pinkBefore << " before, " << pinkPinned << " pinned");
    CHECK(pinkBefore < 5);
    CHECK(pinkPinned > 40);

    // P (the action calls togglePinUnderCursor) over the pinned hand unpins it.
    QCursor::setPos(f.canvas.mapToGlobal(hand.toPoint()));
    waitMs(50);
    f.canvas.togglePinUnderCursor();
    CHECK(pinnedJoints(f.document).empty());
    CHECK(f.document.undoStack()->undoText() == "Unpin RightHand");
    sendMouse(f.canvas, QEvent::MouseMove, QPointF(5, 5), Qt::NoButton, Qt::NoButton); // no hover ring
    CHECK(pinkAround(f.grab(), hand) < 5);
    f.document.undoStack()->undo();
    CHECK(pinnedJoints(f.document) == std::vector<std::string>{"RightHand"});

    // Nowhere near a joint: nothing changes, the user is told why.
    QString refused;
    QObject::connect(&f.canvas, &SketchCanvas::strokeRefused, [&](const QString &m) { refused = m; });
    ctrlClick(f.canvas, QPointF(5, 5));
    CHECK(refused.contains("No joint under the cursor"));
    CHECK(f.document.undoStack()->count() == 2);
    CHECK(f.document.project().keyframes[0].strokes.empty()); // and a Ctrl + click draws no stroke
}

TEST_CASE("a stroke drawn on the canvas after pinning a joint records the pin in the stroke", "[pins]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    ctrlClick(f.canvas, jointPixel(f, "RightHand"));
    REQUIRE(f.document.currentPins().size() == 1);
    const JointPin pin = f.document.currentPins()[0];
    drawThrough(f.canvas, bentLine(f, "head-left_hand", Vec3::UnitZ(), 0.15));
    const Keyframe &key = f.document.project().keyframes.at(0);
    REQUIRE(key.strokes.size() == 1);
    REQUIRE(key.strokes[0].result);
    CHECK(key.strokes[0].pins == std::vector<JointPin>{pin});
    CHECK(key.pins == std::vector<JointPin>{pin}); // still pinned for the next stroke
    CHECK(f.document.undoStack()->count() == 2);
    f.document.undoStack()->undo(); // the stroke; the pin stays
    CHECK(f.document.project().keyframes.at(0).strokes.empty());
    CHECK(f.document.currentPins() == std::vector<JointPin>{pin});
}

// Depends on the lead's solver holding Stroke::pins (issue 13): marked may-fail until it does.
TEST_CASE("a joint pinned on the canvas stays where it was pinned through a stroke", "[pins]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    ctrlClick(f.canvas, jointPixel(f, "RightHand"));
    REQUIRE(f.document.currentPins().size() == 1);
    const JointPin pin = f.document.currentPins()[0];
    drawThrough(f.canvas, bentLine(f, "head-left_hand", Vec3::UnitZ(), 0.15));
    const Character &c = *f.document.character();
    const Vec3 held = worldPositions(c.skeleton, f.document.pose())[c.skeleton.find("RightHand")];
    INFO("pinned hand moved by " << 100 * (held - pin.position).norm() / c.height << " % of the height");
    CHECK((held - pin.position).norm() <= 0.01 * c.height);
}

TEST_CASE("pinning and unpinning a joint say what they did in the status bar", "[pins]")
{
    CanvasFixture f(makeMannequin());
    f.view(ViewPreset::Front);
    QStringList said;
    QObject::connect(&f.canvas, &SketchCanvas::statusMessage, [&](const QString &m) { said << m; });
    const QPointF hand = jointPixel(f, "RightHand");
    ctrlClick(f.canvas, hand);
    ctrlClick(f.canvas, hand);
    CHECK(said == QStringList({"Pinned RightHand where it is on this key", "Unpinned RightHand"}));
}
