// View > Follow Character: playing or scrubbing a sequence whose root walks away keeps the
// character in view when it is on, and leaves the view where it is when it is off.
#include "canvas_testutil.h"

#include "actions.h"
#include "files/autosave.h"
#include "mainwindow.h"
#include "settings.h"

#include "anim/posedata.h"

#include <QAction>
#include <QStandardPaths>
#include <QUndoStack>

using namespace linea;
using namespace linea::test;

namespace {

constexpr int kLength = 48;

/** The mannequin walking (sliding) four heights along x from frame 0 to the last frame. */
Project walkingAway(const Character &character)
{
    Project project;
    project.character = character.spec;
    project.length = kLength;
    const Skeleton &sk = character.skeleton;
    const double height = characterBounds(character, Pose::rest(sk)).sizes().y();
    for (int frame : {0, kLength - 1}) {
        Pose pose = Pose::rest(sk);
        pose.root.x() += frame == 0 ? 0.0 : 4.0 * height;
        Keyframe key;
        key.frame = frame;
        key.interpolation = Interpolation::Linear;
        key.pose = toPoseData(sk, pose);
        project.keyframes.push_back(key);
    }
    return project;
}

/** Joints of the document's pose outside the canvas. */
int jointsOutside(const SketchCanvas &canvas, const Document &document)
{
    const Viewport vp = canvas.viewport();
    int outside = 0;
    for (const Vec3 &p : worldPositions(document.character()->skeleton, document.pose())) {
        const Vec2 q = projectToPixels(canvas.camera(), vp, p);
        outside += q.x() < 0 || q.y() < 0 || q.x() > vp.width || q.y() > vp.height;
    }
    return outside;
}

struct FollowWindow {
    Document document;
    MainWindow window{&document};

    FollowWindow()
    {
        QStandardPaths::setTestModeEnabled(true);
        Character character = makeMannequin();
        Project project = walkingAway(character);
        document.resetProject(std::move(project), std::move(character), {});
        window.actions()->followCharacter()->setChecked(false);
        window.show();
        REQUIRE(waitForExposed(*window.canvas()));
        paintNow(*window.canvas());
        // The pose framed at frame 0: the walk's end is far outside this view.
        document.setCurrentFrame(0);
        window.actions()->frameCharacter()->trigger();
        for (int i = 0; i < 200 && window.canvas()->cameraController().isGliding(); ++i)
            waitMs(10);
        REQUIRE_FALSE(window.canvas()->cameraController().isGliding());
        REQUIRE(jointsOutside(*window.canvas(), document) == 0);
    }
    ~FollowWindow()
    {
        window.actions()->followCharacter()->setChecked(false); // the default for the next run
        window.autosave()->finish();
    }
    /** The most joints outside the view over a scrub through every frame, and the frames with any. */
    std::pair<int, int> scrub()
    {
        int most = 0, frames = 0;
        for (int frame = 0; frame < kLength; ++frame) {
            document.setCurrentFrame(frame);
            const int out = jointsOutside(*window.canvas(), document);
            most = std::max(most, out);
            frames += out > 0;
        }
        return {most, frames};
    }
};

} // namespace

TEST_CASE("View > Follow Character is a checkable, off by default, Shift+F action kept in Settings", "[follow]")
{
    FollowWindow f;
    QAction *follow = f.window.actions()->followCharacter();
    CHECK(follow->isCheckable());
    CHECK(follow->shortcut() == QKeySequence(Qt::SHIFT | Qt::Key_F));
    for (QAction *other : f.window.actions()->all())
        if (other != follow)
            CHECK(other->shortcut() != follow->shortcut());
    follow->setChecked(true);
    CHECK(f.window.settings()->followCharacter());
    CHECK(f.window.canvas()->cameraController().followsCharacter());
    CHECK_FALSE(f.document.undoStack()->canUndo()); // a view setting, not an edit
    follow->setChecked(false);
    CHECK_FALSE(f.window.settings()->followCharacter());
    CHECK_FALSE(f.window.canvas()->cameraController().followsCharacter());
}

TEST_CASE("scrubbing with Follow Character off leaves the view still and the walk leaves it", "[follow]")
{
    FollowWindow f;
    const Vec3 target = f.window.canvas()->orbitCamera().target;
    const auto [most, frames] = f.scrub();
    CHECK(f.window.canvas()->orbitCamera().target == target);
    CHECK(most == int(f.document.character()->skeleton.size())); // the whole character is gone
    CHECK(frames > kLength / 4);
}

TEST_CASE("scrubbing and playing with Follow Character on keep every joint of every frame in view", "[follow]")
{
    FollowWindow f;
    f.window.actions()->followCharacter()->setChecked(true);
    const Vec3 start = f.window.canvas()->orbitCamera().target;
    const auto [most, frames] = f.scrub();
    INFO("most joints outside on a frame: " << most);
    CHECK(frames == 0);
    const Vec3 walked = f.document.pose().root - f.document.poseAt(0).root;
    CHECK((f.window.canvas()->orbitCamera().target - start - walked).norm() < 1e-6 * walked.norm());

    // Playback: every frame it shows, looping back to the start included, keeps the character in view.
    f.document.setCurrentFrame(0);
    int shown = 0, outside = 0;
    QObject::connect(&f.document, &Document::poseChanged, &f.window, [&] {
        ++shown;
        outside += jointsOutside(*f.window.canvas(), f.document);
    });
    QAction *play = f.window.actions()->playPause();
    play->trigger();
    REQUIRE(play->isChecked());
    waitMs(1500);
    play->trigger();
    INFO("frames shown while playing: " << shown);
    CHECK(shown > 5);
    CHECK(outside == 0);
}
