// The timeline and playback under Xvfb: scrubbing poses the canvas, key drags retime in one undo
// step, playback runs in real time and loops, and the frame keys move the cursor.
#include <catch2/catch.hpp>

#include "actions.h"
#include "commands/setinterpolationcommand.h"
#include "document.h"
#include "canvas/framebench.h"
#include "language.h"
#include "playback.h"
#include "canvas/sketchcanvas.h"
#include "timeline/rulerscale.h"
#include "timeline/timelinepanel.h"
#include "timeline/timelineview.h"

#include "anim/keyframeops.h"
#include "anim/posedata.h"

#include <QAction>
#include <QApplication>
#include <QContextMenuEvent>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>
#include <iostream>

using namespace linea;

namespace {

/** A mannequin document keyed at rest on frame 0 and with a raised arm and shifted root on 24. */
void keyTwoPoses(Document &document)
{
    const Skeleton &sk = document.character()->skeleton;
    Project &project = document.projectForEdit();
    Keyframe a, b;
    a.frame = 0;
    a.pose = toPoseData(sk, Pose::rest(sk));
    Pose raised = Pose::rest(sk);
    raised.root += Vec3(0.4, 0, 0);
    for (int j = 0; j < sk.size(); ++j)
        if (sk.names[j].find("Arm") != std::string::npos || sk.names[j].find("Shoulder") != std::string::npos)
            raised.rotations[j] = Quat(Eigen::AngleAxisd(0.8, Vec3::UnitZ()));
    b.frame = 24;
    b.pose = toPoseData(sk, raised);
    project.keyframes = {a, b};
    document.projectEdited();
}

/** The canvas over the timeline panel in one shown window, with the app's actions wired. */
struct ShownTimeline {
    Document document;
    QWidget window;
    Actions actions;
    SketchCanvas *canvas;
    TimelinePanel *panel;

    ShownTimeline()
    {
        document.setCharacter(makeMannequin());
        keyTwoPoses(document);
        auto *layout = new QVBoxLayout(&window);
        canvas = new SketchCanvas(&document, &window);
        panel = new TimelinePanel(&document, &window);
        layout->addWidget(canvas, 1);
        layout->addWidget(panel);
        panel->bindActions(&actions);
        for (QAction *action : actions.playbackActions())
            window.addAction(action);
        window.resize(900, 700);
        window.show();
        REQUIRE(waitForExposed(*canvas));
        paintNow(*canvas);
    }
    TimelineView &view() { return *panel->view(); }
    QPointF rulerPoint(int frame) { return {view().frameX(frame), TimelineView::kRulerHeight / 2.0}; }
    QPointF keyPoint(int frame) { return {view().frameX(frame), double(view().trackY())}; }
};

void wait(int ms)
{
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < ms) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::msleep(1);
    }
}

/** Runs events until done() or the deadline (generous: a loaded machine runs the loop late). */
bool waitUntil(const std::function<bool()> &done, int deadlineMs = 30000)
{
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < deadlineMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::msleep(1);
    }
    return done();
}

void send(QWidget &w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons,
          Qt::KeyboardModifiers mods = Qt::NoModifier)
{
    QMouseEvent event(type, pos, w.mapToGlobal(pos), button, buttons, mods);
    QCoreApplication::sendEvent(&w, &event);
}

void drag(QWidget &w, QPointF from, QPointF to, Qt::KeyboardModifiers mods = {}, int steps = 10)
{
    send(w, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, mods);
    for (int i = 1; i <= steps; ++i)
        send(w, QEvent::MouseMove, from + (to - from) * (double(i) / steps), Qt::NoButton, Qt::LeftButton, mods);
    send(w, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, mods);
}

void click(QWidget &w, QPointF at, Qt::KeyboardModifiers mods = {})
{
    send(w, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, mods);
    send(w, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, mods);
}

double rootX(const Document &d)
{
    return d.pose().root.x();
}

} // namespace

TEST_CASE("ruler labels adapt to zoom and fps", "[timeline]")
{
    CHECK(rulerLabelStep(14, 24) == 5);  // 70 px between labels
    CHECK(rulerLabelStep(3, 24) == 24);  // one label a second once decimal steps no longer fit
    CHECK(rulerLabelStep(3, 30) == 30);
    CHECK(rulerLabelStep(0.5, 24) == 120); // 5 s
    CHECK(rulerLabelStep(60, 24) == 1);
    CHECK(rulerTickStep(5, 14) == 1);
    CHECK(rulerTickStep(24, 3) == 2);
}

TEST_CASE("scrubbing the ruler poses the canvas live", "[timeline]")
{
    ShownTimeline shown;
    QSignalSpy swapped(shown.canvas, &SketchCanvas::framePresented);
    const QImage atRest = shown.canvas->grabFramebuffer();
    const double restX = rootX(shown.document);
    std::vector<int> frames;
    QObject::connect(&shown.document, &Document::currentFrameChanged, [&](int f) { frames.push_back(f); });
    drag(shown.view(), shown.rulerPoint(0), shown.rulerPoint(24));
    REQUIRE(shown.document.currentFrame() == 24);
    CHECK(frames.size() >= 8); // it followed the drag, frame by frame, not only on release
    CHECK(rootX(shown.document) == Approx(restX + 0.4));
    CHECK(waitUntil([&] { return swapped.count() >= 1; })); // the canvas repainted
    CHECK(shown.canvas->grabFramebuffer() != atRest);
    click(shown.view(), shown.rulerPoint(12)); // a click scrubs too: halfway, smooth
    REQUIRE(shown.document.currentFrame() == 12);
    CHECK(rootX(shown.document) == Approx(restX + 0.2).margin(0.01));
}

TEST_CASE("dragging a key retimes it with exactly one undo step", "[timeline]")
{
    ShownTimeline shown;
    QUndoStack &undo = *shown.document.undoStack();
    drag(shown.view(), shown.keyPoint(24), shown.keyPoint(30));
    REQUIRE(findKeyframe(shown.document.project(), 30) == 1);
    CHECK(findKeyframe(shown.document.project(), 24) < 0);
    CHECK(undo.count() == 1);
    CHECK(shown.view().selectedFrames() == std::vector<int>{30}); // the selection follows the key
    undo.undo();
    CHECK(findKeyframe(shown.document.project(), 24) == 1);
    CHECK(shown.view().selectedFrames() == std::vector<int>{24});
    // A drag onto the other key stops next to it and is still one step.
    drag(shown.view(), shown.keyPoint(24), shown.keyPoint(0), {}, 20);
    CHECK(findKeyframe(shown.document.project(), 1) == 1);
    CHECK(undo.count() == 1);
    CHECK(undo.index() == 1);
}

TEST_CASE("Ctrl and Shift click select keys that then move together", "[timeline]")
{
    ShownTimeline shown;
    REQUIRE(shown.document.addKeyframe(12).isEmpty());
    click(shown.view(), shown.keyPoint(0));
    click(shown.view(), shown.keyPoint(24), Qt::ShiftModifier);
    CHECK(shown.view().selectedFrames() == std::vector<int>{0, 12, 24});
    click(shown.view(), shown.keyPoint(12), Qt::ControlModifier);
    CHECK(shown.view().selectedFrames() == std::vector<int>{0, 24});
    const int steps = shown.document.undoStack()->count();
    drag(shown.view(), shown.keyPoint(0), shown.keyPoint(3));
    CHECK(shown.view().selectedFrames() == std::vector<int>{3, 27});
    CHECK(findKeyframe(shown.document.project(), 12) == 1); // not selected: stayed
    CHECK(shown.document.undoStack()->count() == steps + 1);
    click(shown.view(), {shown.view().frameX(40), double(shown.view().trackY())}); // empty track clears
    CHECK(shown.view().selectedFrames().empty());
}

TEST_CASE("the timeline's key edits and the length box report what core refuses", "[timeline]")
{
    ShownTimeline shown;
    QSignalSpy refused(shown.panel, &TimelinePanel::editRefused);
    shown.view().insertKeyframe(6);
    CHECK(findKeyframe(shown.document.project(), 6) == 1);
    shown.view().duplicateSelected(); // to the next free frame
    CHECK(findKeyframe(shown.document.project(), 7) == 2);
    shown.view().setSelectedInterpolation(Interpolation::Step);
    CHECK(keyframeAt(shown.document.project(), 7)->interpolation == Interpolation::Step);
    shown.view().deleteSelected();
    CHECK(findKeyframe(shown.document.project(), 7) < 0);
    CHECK(refused.count() == 0);
    shown.panel->lengthBox()->setValue(10); // the key at 24 would fall off
    CHECK(refused.count() == 1);
    CHECK(shown.document.project().length == 48);
    CHECK(shown.panel->lengthBox()->value() == 48);
    shown.panel->lengthBox()->setValue(60);
    CHECK(shown.document.project().length == 60);
}

TEST_CASE("Ctrl + wheel zooms the ruler about the mouse", "[timeline]")
{
    ShownTimeline shown;
    TimelineView &view = shown.view();
    const double before = view.pixelsPerFrame();
    const QPointF at(view.frameX(10), 5);
    QWheelEvent wheel(at, view.mapToGlobal(at), {}, QPoint(0, 240), Qt::NoButton, Qt::ControlModifier,
                      Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&view, &wheel);
    CHECK(view.pixelsPerFrame() == Approx(before * 1.25 * 1.25));
    CHECK(view.frameX(10) == Approx(at.x()).margin(0.01)); // frame 10 stayed under the mouse
}

// Behaviour only: how fast frames come is the bench's (linea --bench-frames prints the rates).
TEST_CASE("play advances the playhead in order, loops, pauses, and stops at the end without loop",
          "[timeline]")
{
    ShownTimeline shown;
    Playback &playback = *shown.panel->playback();
    REQUIRE(shown.document.setSequenceLength(30).isEmpty());
    shown.document.setCurrentFrame(0);
    std::vector<int> seen{0};
    QObject::connect(&shown.document, &Document::currentFrameChanged, [&](int f) { seen.push_back(f); });
    shown.actions.playPause()->trigger();
    REQUIRE(playback.isPlaying());
    CHECK(shown.actions.playPause()->isChecked());
    // Until it has looped once and gone on a little.
    auto loops = [&] {
        int n = 0;
        for (size_t i = 1; i < seen.size(); ++i)
            n += seen[i] < seen[i - 1];
        return n;
    };
    REQUIRE(waitUntil([&] { return loops() == 1 && seen.back() >= 2; }));
    shown.actions.playPause()->trigger();
    CHECK_FALSE(playback.isPlaying());
    INFO("frames seen: " << Catch::Detail::stringify(seen));
    // Forward every time but once, where it wrapped from the end back to the start.
    int wraps = 0;
    for (size_t i = 1; i < seen.size(); ++i)
        if (seen[i] < seen[i - 1])
            ++wraps;
        else
            CHECK(seen[i] > seen[i - 1]);
    CHECK(wraps == 1);
    CHECK(*std::max_element(seen.begin(), seen.end()) <= 29);
    CHECK(playback.shownFrames() == int(seen.size()) - 1);

    // The frame follows the clock, not the timer's ticks: an event loop held up for half a
    // second (24 fps: 12 frames) skips the frames it missed instead of showing the next one.
    shown.document.setCurrentFrame(0);
    playback.play();
    QThread::msleep(500);
    REQUIRE(waitUntil([&] { return shown.document.currentFrame() != 0; }));
    CHECK(shown.document.currentFrame() >= 11);
    CHECK(playback.droppedFrames() >= 10);
    playback.pause();

    // Paused, the playhead stays.
    const int stopped = shown.document.currentFrame();
    QTest::qWait(200);
    CHECK(shown.document.currentFrame() == stopped);

    shown.actions.loop()->setChecked(false); // without loop, play stops on the last frame
    shown.document.setCurrentFrame(26);
    playback.play();
    REQUIRE(waitUntil([&] { return !playback.isPlaying(); }));
    CHECK(shown.document.currentFrame() == 29);
}

TEST_CASE("Home, End, arrows and Alt + arrows move the current frame", "[timeline][focus]")
{
    ShownTimeline shown;
    REQUIRE(shown.document.addKeyframe(10).isEmpty());
    shown.window.activateWindow();
    REQUIRE(QTest::qWaitForWindowActive(&shown.window));
    shown.canvas->setFocus();
    auto key = [&](Qt::Key k, Qt::KeyboardModifiers mods = {}) {
        QTest::keyClick(shown.canvas, k, mods);
        return shown.document.currentFrame();
    };
    CHECK(key(Qt::Key_End) == 47);
    CHECK(key(Qt::Key_Home) == 0);
    CHECK(key(Qt::Key_Right) == 1);
    CHECK(key(Qt::Key_Right) == 2);
    CHECK(key(Qt::Key_Left) == 1);
    CHECK(key(Qt::Key_Left) == 0);
    CHECK(key(Qt::Key_Left) == 0); // stays inside the sequence
    CHECK(key(Qt::Key_Right, Qt::AltModifier) == 10);
    CHECK(key(Qt::Key_Right, Qt::AltModifier) == 24);
    CHECK(key(Qt::Key_Right, Qt::AltModifier) == 24); // no key after the last
    CHECK(key(Qt::Key_Left, Qt::AltModifier) == 10);
    key(Qt::Key_Space);
    CHECK(shown.panel->playback()->isPlaying());
    key(Qt::Key_Space);
    CHECK_FALSE(shown.panel->playback()->isPlaying());
}

TEST_CASE("a key's menu sets ease in, ease out and ease in-out, and playback samples them", "[timeline][ease]")
{
    ShownTimeline shown;
    TimelineView &view = shown.view();
    // Right click on the key at 0 opens its menu; pick Interpolation > each ease mode.
    for (Interpolation mode : {Interpolation::EaseIn, Interpolation::EaseOut, Interpolation::EaseInOut}) {
        QStringList offered;
        QTimer::singleShot(0, [&] {
            auto *menu = qobject_cast<QMenu *>(QApplication::activePopupWidget());
            REQUIRE(menu);
            QMenu *modes = nullptr;
            for (QAction *action : menu->actions())
                if (action->menu())
                    modes = action->menu();
            REQUIRE(modes);
            for (QAction *action : modes->actions())
                if (!action->isSeparator())
                    offered << action->text();
            for (QAction *action : modes->actions())
                if (action->text() == interpolationName(mode))
                    action->trigger();
            menu->close();
        });
        const QPoint at = shown.keyPoint(0).toPoint();
        QContextMenuEvent event(QContextMenuEvent::Mouse, at, view.mapToGlobal(at));
        QCoreApplication::sendEvent(&view, &event);
        CHECK(offered == QStringList({"Smooth", "Ease In", "Ease Out", "Ease In-Out", "Linear", "Step"}));
        REQUIRE(keyframeAt(shown.document.project(), 0)->interpolation == mode);
        // The canvas's pose at a frame between the keys is the sampler's (what every export writes).
        auto baked = bakeProject(shown.document.character()->skeleton, shown.document.project());
        REQUIRE(baked.ok());
        shown.document.setCurrentFrame(6);
        const Pose expected = samplePose(*baked, 6);
        CHECK((shown.document.pose().root - expected.root).norm() < 1e-12);
        // Ease in is slow at the start, ease out fast: a quarter of the way at frame 6 (of 24)
        // is 1/16 of the move for ease in, 7/16 for ease out (the root moves 0.4 in x).
        const double fraction = (expected.root.x() - shown.document.poseAt(0).root.x()) / 0.4;
        if (mode == Interpolation::EaseIn)
            CHECK(fraction == Approx(1.0 / 16).margin(1e-9));
        if (mode == Interpolation::EaseOut)
            CHECK(fraction == Approx(7.0 / 16).margin(1e-9));
        if (mode == Interpolation::EaseInOut)
            CHECK(fraction == Approx(3.0 / 16 - 2.0 / 64).margin(1e-9));
        shown.document.setCurrentFrame(0);
    }
    CHECK(shown.document.undoStack()->count() == 3);
    CHECK(shown.document.undoStack()->text(0) == QStringLiteral("Set Interpolation to Ease In"));
}

TEST_CASE("the whole sequence fits the timeline and the strip ends with the sequence", "[timeline]")
{
    ShownTimeline shown;
    TimelineView &view = shown.view();
    const double right = view.width() - TimelineView::kMargin;
    CHECK(view.fitsSequence());
    CHECK(view.sequenceEndX() == Approx(right).margin(0.5)); // no dead strip after the last frame
    shown.window.resize(1300, 700);
    wait(50);
    CHECK(view.sequenceEndX() == Approx(view.width() - TimelineView::kMargin).margin(0.5));
    REQUIRE(shown.document.setSequenceLength(120).isEmpty());
    CHECK(view.sequenceEndX() == Approx(view.width() - TimelineView::kMargin).margin(0.5));
    CHECK_FALSE(shown.panel->scrollBar()->isEnabled()); // nothing to scroll while it all fits
}

TEST_CASE("zoomed in, the wheel and the scroll bar scroll the timeline and stop at its ends", "[timeline]")
{
    ShownTimeline shown;
    TimelineView &view = shown.view();
    auto wheel = [&](int dy, Qt::KeyboardModifiers mods) {
        const QPointF at(view.width() / 2.0, 30);
        QWheelEvent event(at, view.mapToGlobal(at), {}, QPoint(0, dy), Qt::NoButton, mods, Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(&view, &event);
    };
    const double fit = view.pixelsPerFrame();
    wheel(120 * 6, Qt::ControlModifier); // zoom in 1.25^6, about 3.8 times
    CHECK(view.pixelsPerFrame() == Approx(std::min(fit * std::pow(1.25, 6), TimelineView::kMaxPixelsPerFrame)));
    CHECK_FALSE(view.fitsSequence());
    QScrollBar &bar = *shown.panel->scrollBar();
    CHECK(bar.isEnabled());
    CHECK(bar.maximum() == int(std::ceil(view.maxScroll())));
    for (int i = 0; i < 60; ++i) // far past the end
        wheel(-120, Qt::NoModifier);
    CHECK(view.scroll() == Approx(view.maxScroll()));
    CHECK(view.sequenceEndX() == Approx(view.width() - TimelineView::kMargin).margin(0.5));
    CHECK(bar.value() == bar.maximum());
    bar.setValue(0); // the bar scrolls the view
    CHECK(view.scroll() == 0);
    CHECK(view.frameX(0) == Approx(TimelineView::kMargin + view.pixelsPerFrame() / 2));
    wheel(120 * 20, Qt::ControlModifier); // past the maximum zoom
    CHECK(view.pixelsPerFrame() == Approx(TimelineView::kMaxPixelsPerFrame));
    wheel(-120 * 40, Qt::ControlModifier); // zoomed out: never past the whole sequence
    CHECK(view.pixelsPerFrame() == Approx(fit));
    CHECK(view.fitsSequence());
    CHECK_FALSE(bar.isEnabled());
}

TEST_CASE("the frame label numbers frames from 0 as the ruler does and gives the count", "[timeline]")
{
    Translations english; // the English plural forms ("1 frame", "48 frames")
    REQUIRE(english.install(localeFor(Language::English)));
    ShownTimeline shown;
    QLabel &label = *shown.panel->frameLabel();
    CHECK(label.text().toStdString() == "Frame 0 / 0–47 (48 frames)");
    shown.document.setCurrentFrame(47);
    CHECK(label.text().toStdString() == "Frame 47 / 0–47 (48 frames)");
    REQUIRE(shown.document.setSequenceLength(25).isEmpty());
    CHECK(label.text().toStdString() == "Frame 24 / 0–24 (25 frames)");
    CHECK_FALSE(shown.document.setSequenceLength(1).isEmpty()); // refused: the key at 24 stays
}
