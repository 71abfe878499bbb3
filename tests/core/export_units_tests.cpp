// The unit of an exported file: centimetres for Maya and MotionBuilder by default, metres on
// request (and for glTF), a BVH rig's own numbers; FBX says its unit in UnitScaleFactor.
#include "exporttakes.h"

#include <catch2/catch.hpp>

using namespace linea;
using namespace linea::test;
namespace fs = std::filesystem;

TEST_CASE("export units resolve per rig and format")
{
    const Character m = makeMannequin();
    REQUIRE(m.metresPerUnit == 1);
    auto units = [&](const Character &c, ExportFormat f, ExportUnits u) { return resolveUnits(c, f, u); };
    CHECK(units(m, ExportFormat::Bvh, ExportUnits::Default)->scale == 100);
    CHECK(units(m, ExportFormat::Fbx, ExportUnits::Default)->metresPerUnit == 0.01);
    CHECK(units(m, ExportFormat::Glb, ExportUnits::Default)->scale == 1);
    CHECK(units(m, ExportFormat::Bvh, ExportUnits::Metres)->scale == 1);
    CHECK(units(m, ExportFormat::Bvh, ExportUnits::Source)->scale == 1);
    CHECK(units(m, ExportFormat::Glb, ExportUnits::Centimetres).message().find("metres by definition") !=
          std::string::npos);
    Character inCm = m;
    inCm.metresPerUnit = 0.01; // an FBX rig in centimetres (UnitScaleFactor 1)
    CHECK(units(inCm, ExportFormat::Bvh, ExportUnits::Default)->scale == 1);
    CHECK(units(inCm, ExportFormat::Bvh, ExportUnits::Metres)->scale == Approx(0.01));
    Character bvhRig = m;
    bvhRig.metresPerUnit = 0; // a BVH file never says
    CHECK(units(bvhRig, ExportFormat::Bvh, ExportUnits::Default)->scale == 1);
    CHECK(units(bvhRig, ExportFormat::Bvh, ExportUnits::Default)->metresPerUnit == 0);
    CHECK(units(bvhRig, ExportFormat::Fbx, ExportUnits::Centimetres).message().find("does not say") !=
          std::string::npos);
    CHECK(describeFileUnit({100, 0.01}) == "1 unit = 1 cm");
    CHECK(describeFileUnit({1, 1}) == "1 unit = 1 m");
    CHECK(describeFileUnit({1, 0.0254}) == "1 unit = 2.54 cm");
    CHECK(describeFileUnit({1, 0}) == "1 unit = 1 unit of the rig");
    CHECK(parseUnits("cm") == ExportUnits::Centimetres);
    CHECK(parseUnits("m") == ExportUnits::Metres);
    CHECK(parseUnits("source") == ExportUnits::Source);
    CHECK_FALSE(parseUnits("inch"));
}

TEST_CASE("each importer learns the rig's unit: FBX from UnitScaleFactor, glTF in metres, BVH unsaid")
{
    const Take take = randomTake("units", makeMannequin(), 7, 3);
    const fs::path dir = fs::temp_directory_path();
    struct Case {
        ExportFormat format;
        ExportUnits units;
        double metresPerUnit;
    };
    for (const Case &c : {Case{ExportFormat::Fbx, ExportUnits::Default, 0.01}, Case{ExportFormat::Fbx, ExportUnits::Metres, 1},
                          Case{ExportFormat::Glb, ExportUnits::Default, 1}, Case{ExportFormat::Bvh, ExportUnits::Default, 0}}) {
        const Exported out = exportTake(take, c.format, dir, c.units);
        auto back = importCharacter(out.file);
        fs::remove(out.file);
        INFO(exportExtension(c.format) << " in " << unitsName(c.units));
        REQUIRE(back.ok());
        CHECK(back->metresPerUnit == Approx(c.metresPerUnit));
        // Numbers times their unit: the mannequin's joints span the same metres, whatever the unit.
        const double metres = restHeight(back->skeleton) * (c.metresPerUnit > 0 ? c.metresPerUnit : 0.01);
        CHECK(metres == Approx(restHeight(take.character.skeleton)).epsilon(1e-6));
    }
}
