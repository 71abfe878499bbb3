// A BVH Linea exported, imported back as motion into a new project (mocap in as keyframes), gives
// the joint positions it was exported from: the units (a cm file on a rig in metres) and the
// renamed joints (mixamorig:Hips -> mixamorig_Hips) find their way back.
#include "exporttakes.h"

#include "anim/sampler.h"

#include <catch2/catch.hpp>

using namespace linea;
using namespace linea::test;
namespace fs = std::filesystem;

namespace {

/** Largest distance between the two projects' joints over every frame, on the same rig. */
double worstDifference(const Character &c, const Project &a, const Project &b)
{
    // What Linea shows and exports: the character's sequence (foot locks, the floor guard).
    auto sa = bakeProject(c, a);
    auto sb = bakeProject(c, b);
    REQUIRE(sa.ok());
    REQUIRE(sb.ok());
    double worst = 0;
    for (int f = 0; f < a.length; ++f) {
        const auto pa = worldPositions(c.skeleton, samplePose(*sa, f));
        const auto pb = worldPositions(c.skeleton, samplePose(*sb, f));
        for (size_t j = 0; j < pa.size(); ++j)
            worst = std::max(worst, (pa[j] - pb[j]).norm());
    }
    return worst;
}

/** Exports the take to BVH in `units`, imports the file as motion into a new project on the rig. */
void roundTrip(const Take &take, ExportUnits units, double expectedScale)
{
    const Exported out = exportTake(take, ExportFormat::Bvh, fs::temp_directory_path(), units);
    auto motion = importBvhMotion(take.character.skeleton, out.file);
    fs::remove(out.file);
    INFO(take.label << ": " << (motion ? "" : motion.message()));
    REQUIRE(motion.ok());
    CHECK(motion->clipScale == Approx(expectedScale).epsilon(1e-12));
    CHECK(motion->fps == Approx(take.project.fps));
    Project again;
    again.character = take.project.character;
    again.floor = take.project.floor;
    again.fps = motion->fps;
    again.length = static_cast<int>(motion->keyframes.size());
    again.keyframes = std::move(motion->keyframes);
    REQUIRE(again.length == take.project.length);
    const double worst = worstDifference(take.character, take.project, again);
    INFO(take.label << " in " << unitsName(units) << ": worst joint difference " << worst << " ("
                    << worst / take.character.height << " of the height)");
    CHECK(worst < 1e-6 * take.character.height);
}

} // namespace

TEST_CASE("a mannequin BVH exported in cm comes back as motion onto the mannequin in metres")
{
    const Take take = randomTake("roundtrip_mannequin", makeMannequin(), 49, 7);
    roundTrip(take, ExportUnits::Default, 0.01);
    roundTrip(take, ExportUnits::Metres, 1.0);
}

TEST_CASE("a rig whose joints were renamed for BVH gets its motion back under its own names")
{
    Character rig = makeMannequin();
    for (std::string &name : rig.skeleton.names)
        name = "mixamorig:" + name;
    REQUIRE(finishCharacter(rig).ok());
    const Take take = randomTake("roundtrip_mixamo", std::move(rig), 31, 8);
    const Exported out = exportTake(take, ExportFormat::Bvh, fs::temp_directory_path());
    REQUIRE(out.summary.renames.size() == static_cast<size_t>(take.character.skeleton.size()));
    CHECK(out.summary.renames[0].from == "mixamorig:Hips");
    CHECK(out.summary.renames[0].to == "mixamorig_Hips");
    fs::remove(out.file);
    roundTrip(take, ExportUnits::Default, 0.01);
}

TEST_CASE("CMU 01_01 and an FBX rig exported by Linea come back as the same motion")
{
    Take cmu = mocapTake("roundtrip_cmu", std::string(LINEA_ASSIMP_MODELS) + "/BVH/01_01.bvh");
    cmu.project.length = 600; // the first five seconds: enough, and quick
    cmu.project.keyframes.resize(600);
    roundTrip(cmu, ExportUnits::Default, 1.0);
    auto fbx = loadCharacter(std::string(LINEA_ASSIMP_MODELS) + "/FBX/huesitos.fbx", ".");
    REQUIRE(fbx.ok());
    roundTrip(randomTake("roundtrip_fbx", std::move(*fbx), 37, 9), ExportUnits::Source, 1.0);
}
