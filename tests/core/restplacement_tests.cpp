// Every character stands on the floor in its rest pose (docs/conventions.md, "World"; issue 13).
#include "character/character.h"
#include "skeleton/skinning.h"

#include "restheights.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace linea;
using namespace linea::test;

namespace {

const std::string kModels = LINEA_ASSIMP_MODELS;


Character imported(const std::string &relative)
{
    auto c = importCharacter(kModels + relative);
    REQUIRE(c.ok());
    return std::move(c).value();
}

} // namespace

TEST_CASE("standing characters' rest poses have their lowest joint on the floor, within -0.5 to +3 % of the height")
{
    struct Case {
        const char *name;
        Character character;
    };
    std::vector<Case> cases;
    cases.push_back({"mannequin", makeMannequin()}); // its soles are under the toe joints: +1.2 %
    cases.push_back({"CMU 01_01", imported("/BVH/01_01.bvh")});
    cases.push_back({"Boxing_Toes", imported("/BVH/Boxing_Toes.bvh")});
    for (const Case &c : cases) {
        const double h = c.character.height;
        REQUIRE(h > 0);
        const double lowest = lowestJoint(c.character) / h;
        INFO(c.name << ": lowest joint at " << 100 * lowest << " % of the height " << h << ", floor offset "
                    << c.character.floorOffset);
        CHECK(lowest >= -0.005);
        CHECK(lowest <= 0.03);
    }
}

TEST_CASE("a humanoid lying in its file (BCN_Epileptic.X) stands up on the floor once its extremities are known")
{
    // The file has the body along -Z with its back down (Assimp's own OBJ export shows the same).
    // Imported alone it is no humanoid Linea can tell, so it keeps its file's axes and lies on the
    // floor: its spine 12 % of its 0.76 thickness up. With its extremities given (a project's
    // "humanoid"), it stands up (upright_tests.cpp): on its toes, 1.6 % of its 1.91 height up.
    const Character x = imported("/X/BCN_Epileptic.X");
    CHECK(lowestVertex(x) == 0.0);
    CHECK(x.floorOffset == Approx(0.2759).margin(1e-3));
    CHECK(lowestJoint(x) / x.height == Approx(0.123).margin(0.002));
    CHECK(x.uprightRotation.coeffs() == Quat::Identity().coeffs());

    Character standing = x;
    REQUIRE(finishCharacter(standing, {{"root", "B_LowerPelvis"},
                                       {"head", "B_Root_Neck_H"},
                                       {"left_hand", "B_Hand_Left"},
                                       {"right_hand", "B_Hand_Right"},
                                       {"left_foot", "B_Ankle_Left"},
                                       {"right_foot", "B_Ankle_Right"}})
                .ok());
    INFO("standing: lowest joint " << 100 * lowestJoint(standing) / standing.height << " % of " << standing.height);
    CHECK(lowestVertex(standing) == 0.0);
    CHECK(standing.height == Approx(x.restExtent).epsilon(1e-6));
    CHECK(lowestJoint(standing) / standing.height >= -0.005);
    CHECK(lowestJoint(standing) / standing.height <= 0.03);
}

TEST_CASE("a rig without a mesh stands on its lowest joint, end sites included")
{
    const Character cmu = imported("/BVH/01_01.bvh");
    CHECK(lowestJoint(cmu) == Approx(0).margin(1e-9 * cmu.height));
    // CMU's hierarchy with zero channels has its root at the origin and its feet below it.
    CHECK(cmu.floorOffset > 0.5 * cmu.height);
    CHECK(cmu.skeleton.restTranslations[0].y() == Approx(cmu.floorOffset).margin(1e-9));

    // The mannequin's mesh already stood on the floor: nothing moves.
    const Character m = makeMannequin();
    CHECK(m.floorOffset == 0.0);
    CHECK(lowestVertex(m) == 0.0);
}

TEST_CASE("standing on the floor moves the bind-pose mesh with the skeleton, so posed skinning is unchanged")
{
    // A two-bone leg hanging from a root at the origin, with a three-vertex "mesh" below it.
    Character c;
    c.spec = "test";
    c.skeleton.addJoint("root", -1, Vec3(0, 0, 0));
    c.skeleton.addJoint("knee", 0, Vec3(0, -0.5, 0));
    c.skeleton.addJoint("foot", 1, Vec3(0, -0.5, 0.1));
    SkinnedMesh mesh;
    mesh.positions = {Vec3f(0, -0.2f, 0), Vec3f(0, -0.7f, 0), Vec3f(0.05f, -1.05f, 0.1f)};
    mesh.joints = {{0, 0, 0, 0}, {1, 0, 0, 0}, {2, 0, 0, 0}};
    mesh.weights = {{1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}};
    mesh.indices = {0, 1, 2};
    c.meshes.push_back(mesh);
    const Character before = c;
    REQUIRE(finishCharacter(c).ok());
    CHECK(c.floorOffset == Approx(1.05));
    CHECK(lowestVertex(c) == 0.0);

    Pose bent = Pose::rest(before.skeleton);
    bent.rotations[1] = Quat(Eigen::AngleAxisd(0.7, Vec3::UnitX()));
    const std::vector<Vec3f> old = skinPositions(before.meshes[0], skinningTransforms(before.skeleton, bent));
    bent.root.y() += c.floorOffset;
    const std::vector<Vec3f> now = skinPositions(c.meshes[0], skinningTransforms(c.skeleton, bent));
    for (size_t i = 0; i < old.size(); ++i)
        CHECK((now[i] - old[i] - Vec3f(0, float(c.floorOffset), 0)).norm() < 1e-6f);
}

TEST_CASE("finishing a character twice (import, then a humanoid override) stands it on the floor once")
{
    Character c = imported("/BVH/Boxing_Toes.bvh");
    const Character once = c;
    REQUIRE(finishCharacter(c, {{"left_hand", "LeftWrist"}}).ok());
    CHECK(c.floorOffset == once.floorOffset);
    for (int j = 0; j < c.skeleton.size(); ++j)
        CHECK(c.skeleton.restTranslations[j] == once.skeleton.restTranslations[j]);
    CHECK(c.height == once.height);
    CHECK(lowestJoint(c) == lowestJoint(once));
}
