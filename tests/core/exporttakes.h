#pragma once
// Sequences on real rigs for the export tests (foreign_readers_tests, export_roundtrip_tests):
// a project of random keys on a rig, or a mocap clip imported onto its own rig.

#include "bvh_test_support.h"

#include "anim/motionimport.h"
#include "anim/posedata.h"
#include "character/character.h"
#include "export/exportanimation.h"
#include "project/project.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

namespace linea::test {

/** A rig and a sequence on it, as a user's project holds them. */
struct Take {
    std::string label;
    Character character;
    Project project;
};

/** Keys of random poses (and a wandering root) every few frames, played smooth. */
inline Take randomTake(const std::string &label, Character character, int length, unsigned seed)
{
    Project p;
    p.character = character.spec;
    p.fps = 24;
    p.length = length;
    // Random poses fly through the floor and fold every joint: with the floor on, the foot guard
    // and the joint limits chase each other on them (issue 27: one pass of each is not a fixed
    // point there, so a re-imported export would be guarded again). The floor stays off.
    p.floor = false;
    std::mt19937 rng(seed);
    for (int f = 0; f < length; f += 6) {
        Keyframe k;
        k.frame = f;
        k.pose = toPoseData(character.skeleton,
                            randomPose(character.skeleton, rng, 1.2, 0.3 * character.height));
        p.keyframes.push_back(std::move(k));
    }
    return {label, std::move(character), std::move(p)};
}

/** A mocap clip imported onto its own rig, one keyframe per clip frame (motion import). */
inline Take mocapTake(const std::string &label, const std::string &path)
{
    auto character = loadCharacter(path, ".");
    REQUIRE(character.ok());
    auto motion = importBvhMotion(character->skeleton, path);
    INFO(path << ": " << (motion ? "" : motion.message()));
    REQUIRE(motion.ok());
    Project p;
    p.character = path;
    p.fps = motion->fps;
    p.length = static_cast<int>(motion->keyframes.size());
    p.keyframes = std::move(motion->keyframes);
    return {label, std::move(*character), std::move(p)};
}

struct Exported {
    std::filesystem::path file;
    ExportSummary summary;
};

inline Exported exportTake(const Take &take, ExportFormat format, const std::filesystem::path &dir, ExportUnits units = {})
{
    const std::filesystem::path file = dir / (take.label + "." + exportExtension(format));
    const ExportSettings settings{format, file, 0, take.project.length - 1, take.project.fps, units};
    auto summary = exportAnimation(take.project, take.character, settings);
    INFO(take.label << ": " << (summary ? "" : summary.message()));
    REQUIRE(summary.ok());
    return {file, *summary};
}

} // namespace linea::test
