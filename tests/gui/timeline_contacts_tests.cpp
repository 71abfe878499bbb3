// The timeline shows where a contact holds (issue 13, "Foot lock between keys"): a bar a limb under
// the keys of every segment whose two keys plant that limb at the same place, with a tooltip.
#include <catch2/catch.hpp>

#include "../support/stancepose.h"
#include "canvas/framebench.h"
#include "document.h"
#include "timeline/timelinepanel.h"
#include "timeline/timelineview.h"

#include <QCoreApplication>
#include <QHelpEvent>
#include <QToolTip>

using namespace linea;

namespace {

bool isFootBrown(QRgb p)
{
    return std::abs(qRed(p) - 150) < 25 && std::abs(qGreen(p) - 110) < 25 && std::abs(qBlue(p) - 60) < 25;
}

/** Foot-brown pixels in the column at x, below the track's centre. */
int brownBelowKeys(const QImage &image, int x, int fromY)
{
    int n = 0;
    for (int y = fromY; y < image.height(); ++y)
        n += isFootBrown(image.pixel(x, y));
    return n;
}

} // namespace

TEST_CASE("the timeline draws a bar under a segment where both feet stay planted, with a tooltip", "[timeline][grounding]")
{
    Document document;
    document.setCharacter(makeMannequin());
    const Character &c = *document.character();
    Project p = test::restThenStance(c, kMannequinSpec);
    p.length = 48;
    p.keyframes[0].contacts = plantedContacts(c, Pose::rest(c.skeleton), kContactTolerance);
    p.keyframes[1].contacts = plantedContacts(c, toPose(c.skeleton, *p.keyframes[1].pose), kContactTolerance);
    document.resetProject(p, makeMannequin(), QString());
    REQUIRE(document.limbLocks().size() == 2);

    TimelinePanel panel(&document);
    panel.resize(900, 120);
    panel.show();
    REQUIRE(waitForExposed(panel));
    TimelineView &view = *panel.view();
    const QImage image = view.grab().toImage();
    const int below = view.trackY() + 4;
    const int inside = int(view.frameX(12)), after = int(view.frameX(36));
    INFO("brown pixels at frame 12: " << brownBelowKeys(image, inside, below) << ", at frame 36: "
                                      << brownBelowKeys(image, after, below));
    CHECK(brownBelowKeys(image, inside, below) >= 2); // one bar a foot
    CHECK(brownBelowKeys(image, after, below) == 0);  // after the last key nothing holds

    // Hovering a bar names the foot and the frames.
    bool tipped = false;
    for (int y = below; y < view.height() && !tipped; ++y) {
        const QPoint at(inside, y);
        QHelpEvent help(QEvent::ToolTip, at, view.mapToGlobal(at));
        QCoreApplication::sendEvent(&view, &help);
        tipped = QToolTip::isVisible() && QToolTip::text().contains("planted from frame 0 to 24");
    }
    CHECK(tipped);

    // A key that lifts the feet: no bar.
    Project lifted = p;
    lifted.keyframes[1].contacts.clear();
    document.resetProject(lifted, makeMannequin(), QString());
    CHECK(document.limbLocks().empty());
    view.repaint();
    CHECK(brownBelowKeys(view.grab().toImage(), inside, below) == 0);
}
