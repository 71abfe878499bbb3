// The project's character placement (issue 16): where a rig that is the old one's skeleton again
// stands at rest and how tall it counts, read, written and validated in the project file, and
// applied when the project loads its character.
#include <catch2/catch.hpp>

#include "projectdiff.h"

#include "anim/projectcharacter.h"
#include "project/projectio.h"

#include <string>

using namespace linea;

namespace {

std::string withPlacement(const std::string &placement)
{
    return R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin",
      "character_placement": )" +
           placement + R"(, "fps": 24, "length": 48, "keyframes": []})";
}

std::string refusal(const std::string &text)
{
    auto parsed = parseProject(text);
    REQUIRE_FALSE(parsed);
    return parsed.message();
}

} // namespace

TEST_CASE("a character placement survives a save and load round trip bit for bit, and old files have none")
{
    Project p;
    p.characterPlacement = CharacterPlacement{95.00000000000001, 175.0};
    const std::string text = serializeProject(p);
    CHECK(text.find("\"character_placement\": {\"floor_offset\": 95.00000000000001, \"height\": 175},") !=
          std::string::npos);
    auto back = parseProject(text);
    REQUIRE(back);
    CHECK(test::diffProjects(*back, p) == "");
    CHECK(serializeProject(*back) == text);
    auto old = parseProject(R"({"format": "linea-project", "version": 1, "character": "builtin:mannequin",
      "fps": 24, "length": 48, "keyframes": []})");
    REQUIRE(old);
    CHECK_FALSE(old->characterPlacement);
    CHECK(serializeProject(*old).find("character_placement") == std::string::npos);
}

TEST_CASE("bad character placements are refused with their JSON path and the problem")
{
    CHECK(refusal(withPlacement("1")) == "character_placement: expected an object, got 1");
    CHECK(refusal(withPlacement(R"({"height": 1.75})")) == "character_placement.floor_offset: missing");
    CHECK(refusal(withPlacement(R"({"floor_offset": 0.95})")) == "character_placement.height: missing");
    CHECK(refusal(withPlacement(R"({"floor_offset": "up", "height": 1.75})")).starts_with(
        "character_placement.floor_offset: expected a number"));
    CHECK(refusal(withPlacement(R"({"floor_offset": 0.95, "height": 0})")) ==
          "character_placement.height: expected the character's height, a positive number, got 0");
    CHECK(refusal(withPlacement(R"({"floor_offset": 0.95, "height": -2})")) ==
          "character_placement.height: expected the character's height, a positive number, got -2");
    CHECK(refusal(withPlacement(R"({"floor_offset": 1e999, "height": 1.75})")).starts_with(
        "character_placement.floor_offset:"));
}

TEST_CASE("a project's character is loaded standing where its placement says, mesh and rest pose alike")
{
    Project p;
    p.characterPlacement = CharacterPlacement{0.1, 2.0};
    auto placed = loadProjectCharacter(p, ".");
    REQUIRE(placed.ok());
    const Character plain = makeMannequin();
    CHECK(placed->floorOffset == 0.1);
    CHECK(placed->height == 2.0);
    CHECK(placed->skeleton.restTranslations[0].y() == Approx(plain.skeleton.restTranslations[0].y() + 0.1));
    REQUIRE(placed->meshes.size() == plain.meshes.size());
    CHECK(placed->meshes[0].positions[0].y() == Approx(plain.meshes[0].positions[0].y() + 0.1f));
    for (int j = 1; j < plain.skeleton.size(); ++j) // only the root moves: the skeleton is the same
        CHECK(placed->skeleton.restTranslations[j] == plain.skeleton.restTranslations[j]);
    p.characterPlacement.reset();
    auto unplaced = loadProjectCharacter(p, ".");
    REQUIRE(unplaced.ok());
    CHECK(unplaced->skeleton.restTranslations[0] == plain.skeleton.restTranslations[0]);
    CHECK(unplaced->height == plain.height);
}
