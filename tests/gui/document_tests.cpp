// The document, headless: what it owns and what it tells its views.
#include <catch2/catch.hpp>

#include "document.h"
#include "testcharacter.h"

#include <QSignalSpy>
#include <QUndoStack>

using namespace linea;

TEST_CASE("setting a character puts it at rest and tells the views once")
{
    Document document;
    REQUIRE(document.character() == nullptr);
    REQUIRE(document.undoStack() != nullptr);
    QSignalSpy characterSpy(&document, &Document::characterChanged);
    QSignalSpy poseSpy(&document, &Document::poseChanged);
    document.setCharacter(test::makeBoxFigure());
    REQUIRE(characterSpy.count() == 1);
    REQUIRE(poseSpy.count() == 1);
    REQUIRE(document.character()->skeleton.size() == 17);
    REQUIRE(document.project().character == "test:boxfigure");
    REQUIRE(document.pose().rotations.size() == 17);
    REQUIRE(document.pose().root == Vec3(0, 0.95, 0));
}

TEST_CASE("the current frame changes only when it differs")
{
    Document document;
    QSignalSpy spy(&document, &Document::currentFrameChanged);
    document.setCurrentFrame(0);
    REQUIRE(spy.count() == 0);
    document.setCurrentFrame(12);
    REQUIRE(spy.count() == 1);
    REQUIRE(spy.at(0).at(0).toInt() == 12);
    REQUIRE(document.currentFrame() == 12);
}
