// The built-in mannequin: an artist's wooden figure, 1.75 m, Y up, facing +Z, its left on +X.
#include "character/mannequin.h"
#include "character/character.h"

#include <cmath>

namespace linea {

namespace {

struct JointSpec {
    std::string name;
    std::string parent; ///< empty for the root
    Vec3 offset;
};

// Arms hang 45 degrees below horizontal: a bone of length l points (+-l/sqrt2, -l/sqrt2, 0).
const double kDiag = std::sqrt(0.5);

void addLimbs(std::vector<JointSpec> &specs, double side)
{
    const std::string s = side > 0 ? "Left" : "Right";
    specs.insert(specs.end(), {
                                  {s + "Shoulder", "Spine1", {side * 0.04, 0.17, 0}},
                                  {s + "Arm", s + "Shoulder", {side * 0.15, 0, 0}},
                                  {s + "ForeArm", s + "Arm", {side * 0.28 * kDiag, -0.28 * kDiag, 0}},
                                  {s + "Hand", s + "ForeArm", {side * 0.25 * kDiag, -0.25 * kDiag, 0}},
                                  {s + "Hand_End", s + "Hand", {side * 0.18 * kDiag, -0.18 * kDiag, 0}},
                                  {s + "UpLeg", "Hips", {side * 0.09, -0.04, 0}},
                                  {s + "Leg", s + "UpLeg", {0, -0.43, 0}},
                                  {s + "Foot", s + "Leg", {0, -0.40, 0}},
                                  {s + "ToeBase", s + "Foot", {0, -0.06, 0.13}},
                                  {s + "Toe_End", s + "ToeBase", {0, 0, 0.07}},
                              });
}

std::vector<JointSpec> jointSpecs()
{
    std::vector<JointSpec> specs = {
        {"Hips", "", {0, 0.95, 0}},        {"Spine", "Hips", {0, 0.12, 0}},
        {"Spine1", "Spine", {0, 0.18, 0}}, {"Neck", "Spine1", {0, 0.22, 0}},
        {"Head", "Neck", {0, 0.09, 0}},    {"HeadTop_End", "Head", {0, 0.19, 0}},
    };
    addLimbs(specs, 1.0);
    addLimbs(specs, -1.0);
    return specs;
}

} // namespace

Skeleton mannequinSkeleton()
{
    Skeleton skeleton;
    for (const JointSpec &spec : jointSpecs())
        skeleton.addJoint(spec.name, spec.parent.empty() ? -1 : skeleton.find(spec.parent), spec.offset);
    return skeleton;
}

Character makeMannequin()
{
    Character character;
    character.spec = kMannequinSpec;
    character.metresPerUnit = 1.0;
    character.skeleton = mannequinSkeleton();
    character.meshes.push_back(mannequinMesh(character.skeleton));
    // The mannequin is a known-good humanoid; finishing it cannot fail.
    (void)finishCharacter(character);
    return character;
}

} // namespace linea
