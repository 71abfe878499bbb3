// File > New frames the whole new character, whatever the view was (it once opened so close the
// head was cut off).
#include "canvas_testutil.h"

#include "actions.h"
#include "files/autosave.h"
#include "mainwindow.h"

#include <QAction>
#include <QStandardPaths>

using namespace linea;
using namespace linea::test;

TEST_CASE("File > New frames the whole character, head and feet, after a close-up", "[files]")
{
    QStandardPaths::setTestModeEnabled(true);
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    window.show();
    SketchCanvas &canvas = *window.canvas();
    REQUIRE(waitForExposed(canvas));
    paintNow(canvas);
    // A close-up on the chest: the head and the feet are out of view.
    OrbitCamera close = canvas.orbitCamera();
    close.distance *= 0.15;
    canvas.setOrbitCamera(close);
    const auto outside = [&] {
        const Viewport vp = canvas.viewport();
        const Character &character = *document.character();
        const Eigen::AlignedBox3d box = characterBounds(character, document.pose());
        std::vector<Vec3> points = worldPositions(character.skeleton, document.pose());
        const Vec3 c = box.center();
        points.push_back({c.x(), box.max().y(), c.z()}); // the top of the head
        points.push_back({c.x(), box.min().y(), c.z()}); // the soles
        int n = 0;
        for (const Vec3 &p : points) {
            const Vec2 q = projectToPixels(canvas.camera(), vp, p);
            n += q.x() < 0 || q.y() < 0 || q.x() > vp.width || q.y() > vp.height;
        }
        return n;
    };
    REQUIRE(outside() > 0);
    window.actions()->newProject()->trigger(); // nothing to save: no question asked
    paintNow(canvas);
    for (int i = 0; i < 100 && canvas.cameraController().isGliding(); ++i)
        waitMs(10);
    CHECK(outside() == 0);
    CHECK(canvas.orbitCamera().distance > 2 * close.distance);
    window.autosave()->finish();
}
