#include "project/project.h"
#include "stroke/stroke.h"

#include <catch2/catch.hpp>

using namespace linea;

TEST_CASE("interpolation ids read back to the same interpolation")
{
    for (Interpolation i : kInterpolations)
        CHECK(interpolationFromId(interpolationId(i)) == i);
    CHECK(std::size(kInterpolations) == 6);
    CHECK(std::string(interpolationId(Interpolation::Smooth)) == "smooth");
    CHECK(std::string(interpolationId(Interpolation::Linear)) == "linear");
    CHECK(std::string(interpolationId(Interpolation::Step)) == "step");
    CHECK(std::string(interpolationId(Interpolation::EaseIn)) == "ease_in");
    CHECK(std::string(interpolationId(Interpolation::EaseOut)) == "ease_out");
    CHECK(std::string(interpolationId(Interpolation::EaseInOut)) == "ease_in_out");
    CHECK_FALSE(interpolationFromId("Smooth"));
    CHECK_FALSE(interpolationFromId("cubic"));
    CHECK_FALSE(interpolationFromId(""));
}

TEST_CASE("stroke kind ids read back to the same kind")
{
    CHECK(std::string(strokeKindId(StrokeKind::LineOfAction)) == "line_of_action");
    CHECK(std::string(strokeKindId(StrokeKind::Secondary)) == "secondary");
    for (StrokeKind k : {StrokeKind::LineOfAction, StrokeKind::Secondary})
        CHECK(strokeKindFromId(strokeKindId(k)) == k);
    CHECK_FALSE(strokeKindFromId("line-of-action"));
    CHECK_FALSE(strokeKindFromId(""));
}
