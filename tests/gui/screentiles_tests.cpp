// tileRuns (canvas/screentiles.h): the framebuffer tiles a screen pass covers.
#include "canvas/screentiles.h"

#include <catch2/catch.hpp>

using namespace linea;

namespace {
int coveredBy(const std::vector<QRect> &runs, QPoint p)
{
    return int(std::count_if(runs.begin(), runs.end(), [&](const QRect &r) { return r.contains(p); }));
}
} // namespace

TEST_CASE("tile runs cover every pixel of the boxes once and skip the gap between them")
{
    const QRect bounds(0, 0, 1600, 1000);
    const std::vector<QRect> boxes{QRect(10, 10, 50, 40), QRect(400, 20, 30, 30), QRect(1590, 990, 40, 40)};
    const std::vector<QRect> runs = tileRuns(boxes, bounds, 32);
    for (const QRect &box : boxes)
        for (int y = box.top(); y <= box.bottom(); ++y)
            for (int x = box.left(); x <= box.right(); ++x)
                if (bounds.contains(x, y))
                    REQUIRE(coveredBy(runs, {x, y}) == 1);
    CHECK(coveredBy(runs, {200, 30}) == 0); // between the first two boxes
    CHECK(coveredBy(runs, {800, 500}) == 0);
    for (const QRect &r : runs)
        CHECK(bounds.contains(r)); // clipped: the third box hangs over the corner
    // The first box spans tiles 0..1 across and rows 0..1: one run a row.
    CHECK(std::count_if(runs.begin(), runs.end(), [](const QRect &r) { return r.left() == 0; }) == 2);
    CHECK(runs.front() == QRect(0, 0, 64, 32));
}

TEST_CASE("touching boxes merge into one run a row, and nothing gives nothing")
{
    const std::vector<QRect> boxes{QRect(0, 0, 40, 10), QRect(40, 0, 40, 10)};
    const std::vector<QRect> runs = tileRuns(boxes, QRect(0, 0, 200, 100), 16);
    REQUIRE(runs.size() == 1);
    CHECK(runs[0] == QRect(0, 0, 80, 16));
    CHECK(tileRuns({}, QRect(0, 0, 200, 100), 16).empty());
    CHECK(tileRuns(boxes, QRect(), 16).empty());
    CHECK(tileRuns(std::vector<QRect>{QRect(500, 500, 10, 10)}, QRect(0, 0, 200, 100), 16).empty());
}
