// The optional "reference_images" of a project: read, written, validated.
#include <catch2/catch.hpp>

#include "project/projectio.h"

using namespace linea;

namespace {
const char *kWithImages = R"({
  "format": "linea-project", "version": 1, "character": "builtin:mannequin",
  "fps": 24, "length": 48, "keyframes": [],
  "reference_images": [
    {"path": "photos/dancer.jpg", "opacity": 0.4},
    {"path": "/abs/pose12.png", "opacity": 1, "frame": 12}
  ]
})";
}

TEST_CASE("reference images are read with their opacity and optional frame", "[refimage]")
{
    auto project = parseProject(kWithImages);
    REQUIRE(project);
    REQUIRE(project->referenceImages.size() == 2);
    CHECK(project->referenceImages[0].path == "photos/dancer.jpg");
    CHECK(project->referenceImages[0].opacity == 0.4);
    CHECK_FALSE(project->referenceImages[0].frame);
    REQUIRE(project->referenceImages[1].frame);
    CHECK(*project->referenceImages[1].frame == 12);
}

TEST_CASE("reference images survive a save and load round trip", "[refimage]")
{
    Project p;
    p.referenceImages.push_back({"ref/a b.png", 0.25, std::nullopt});
    p.referenceImages.push_back({"ref/c.png", 0.75, 3});
    const std::string text = serializeProject(p);
    CHECK(text.find("\"reference_images\"") != std::string::npos);
    auto back = parseProject(text);
    REQUIRE(back);
    CHECK(back->referenceImages == p.referenceImages);
    // A project without images writes no field at all (files from before stay byte-identical).
    CHECK(serializeProject(Project{}).find("reference_images") == std::string::npos);
}

TEST_CASE("bad reference images are refused with their JSON path", "[refimage]")
{
    Project p;
    p.referenceImages.push_back({"a.png", 1.5, std::nullopt});
    auto bad = validateProject(p);
    REQUIRE_FALSE(bad);
    CHECK(bad.message().find("reference_images[0].opacity") != std::string::npos);
    p.referenceImages[0] = {"a.png", 0.5, 48}; // length is 48: frames 0..47
    bad = validateProject(p);
    REQUIRE_FALSE(bad);
    CHECK(bad.message().find("reference_images[0].frame") != std::string::npos);
    p.referenceImages[0] = {"", 0.5, std::nullopt};
    CHECK_FALSE(validateProject(p));
    auto parsed = parseProject(R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin",
      "fps": 24, "length": 48, "keyframes": [], "reference_images": [{"opacity": 0.5}]})");
    REQUIRE_FALSE(parsed);
    CHECK(parsed.message().find("reference_images[0].path") != std::string::npos);
}
