// Changing a project's character: the same skeleton again (a BVH Linea exported of it, in
// centimetres or metres, other rest rotations, other joint order) carries every pose and stroke
// over; another rig is solved again (issue 16, item 4).
#include "anim/characterchange.h"
#include "anim/posedata.h"
#include "anim/projectcharacter.h"
#include "anim/strokeops.h"
#include "export/exportanimation.h"
#include "project/projectio.h"
#include "solve/strokehistory.h"
#include "testrigs.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <numeric>

#include <unistd.h>

using namespace linea;

namespace {

Project jump()
{
    auto project = loadProject(LINEA_SOURCE_DIR "/resources/examples/jump.linea");
    REQUIRE(project.ok());
    return std::move(project.value());
}

const Character &mannequin()
{
    static const Character c = makeMannequin();
    return c;
}

/** Writes the BVH that `linea-cli export` writes of the project on `character`, in `units`. */
void exportBvh(const Project &project, const Character &character, ExportUnits units,
               const std::filesystem::path &path)
{
    ExportSettings settings;
    settings.path = path;
    settings.units = units;
    settings.lastFrame = project.length - 1;
    settings.fps = project.fps;
    REQUIRE(exportAnimation(project, character, settings).ok());
}

/** The rig of the BVH that `linea-cli export` writes of the project, in `units`, loaded as a character. */
Character exportedRig(const Project &project, ExportUnits units, const Character &character = mannequin())
{
    const auto path =
        std::filesystem::temp_directory_path() /
        (std::string("linea-samerig-") + unitsName(units) + "-" + std::to_string(::getpid()) + ".bvh");
    exportBvh(project, character, units, path);
    auto rig = loadCharacter(path.string(), {}); // through linea-import, as File > Import Character
    std::filesystem::remove(path);
    INFO(path << ": " << (rig ? std::string() : rig.message()));
    REQUIRE(rig.ok());
    return std::move(rig.value());
}

/** The mannequin built again with other rest rotations (and its joints in another order), posing alike. */
Character turnedRests()
{
    const Skeleton &a = mannequin().skeleton;
    const std::vector<RigidTransform> rest = restWorldTransforms(a);
    const auto children = a.children();
    Character c = mannequin();
    c.skeleton = Skeleton();
    std::vector<int> newIndex(a.names.size(), -1);
    std::vector<Quat> world(a.names.size());
    std::vector<int> stack{0};
    while (!stack.empty()) { // depth first, the last child first: another joint order
        const int j = stack.back();
        stack.pop_back();
        world[j] = Quat(Eigen::AngleAxisd(0.2 + 0.15 * j, Vec3(1, 2, 3 - j % 4).normalized()));
        const int p = a.parents[j];
        const Quat parentWorld = p < 0 ? Quat::Identity() : world[p];
        const Vec3 offset = p < 0 ? rest[j].translation : Vec3(rest[j].translation - rest[p].translation);
        newIndex[j] =
            c.skeleton.addJoint(a.names[j], p < 0 ? -1 : newIndex[p], parentWorld.conjugate() * offset,
                                parentWorld.conjugate() * world[j]);
        for (int child : children[j])
            stack.push_back(child);
    }
    c.meshes.clear(); // skinned to the old joint order
    REQUIRE(finishCharacter(c).ok());
    return c;
}

/** Every key's joints, on the new rig, where the mapping puts the old rig's. */
void checkJointsMapped(const Project &before, const Project &after, const Character &from,
                       const Character &to, const WorldMapping &mapping, double tolerance)
{
    REQUIRE(before.keyframes.size() == after.keyframes.size());
    const auto match = matchSameSkeleton(from.skeleton, to.skeleton);
    REQUIRE(match);
    for (size_t k = 0; k < before.keyframes.size(); ++k) {
        const Keyframe &b = before.keyframes[k], &a = after.keyframes[k];
        REQUIRE(b.pose.has_value() == a.pose.has_value());
        if (!b.pose)
            continue;
        const auto oldJoints = worldPositions(from.skeleton, toPose(from.skeleton, *b.pose));
        const auto newJoints = worldPositions(to.skeleton, toPose(to.skeleton, *a.pose));
        double worst = 0;
        for (int j = 0; j < to.skeleton.size(); ++j)
            worst = std::max(worst, (newJoints[j] - mapping.apply(oldJoints[match->fromJoint[j]])).norm());
        INFO("frame " << b.frame << ": worst joint " << worst << " from where the old pose put it");
        CHECK(worst <= tolerance);
    }
}

/** Each stroke's drawn points and each pose's joints, seen through the stroke's camera, as before. */
void checkStrokesOnPoses(const Project &before, const Project &after, const Character &from,
                         const Character &to)
{
    const auto match = matchSameSkeleton(from.skeleton, to.skeleton);
    REQUIRE(match);
    for (size_t k = 0; k < before.keyframes.size(); ++k) {
        const Keyframe &b = before.keyframes[k], &a = after.keyframes[k];
        REQUIRE(a.strokes.size() == b.strokes.size());
        if (!b.pose)
            continue;
        const auto oldJoints = worldPositions(from.skeleton, toPose(from.skeleton, *b.pose));
        const auto newJoints = worldPositions(to.skeleton, toPose(to.skeleton, *a.pose));
        for (size_t s = 0; s < b.strokes.size(); ++s) {
            const Stroke &sb = b.strokes[s], &sa = a.strokes[s];
            CHECK(sa.points == sb.points);
            CHECK(sa.viewport.width == sb.viewport.width);
            CHECK(sa.bodyLine == sb.bodyLine);
            REQUIRE(sa.result);
            CHECK(sa.result->bodyLine == sb.result->bodyLine);
            double worst = 0;
            for (int j = 0; j < to.skeleton.size(); ++j) {
                const Vec2 was = projectToPixels(sb.camera, sb.viewport, oldJoints[match->fromJoint[j]]);
                const Vec2 now = projectToPixels(sa.camera, sa.viewport, newJoints[j]);
                worst = std::max(worst, (now - was).norm());
            }
            INFO("frame " << b.frame << " stroke " << s << ": a joint moved " << worst << " px on screen");
            CHECK(worst < 1e-3);
        }
    }
}

} // namespace

TEST_CASE("the same skeleton is matched by name, parents and rest positions up to units and placement")
{
    const Skeleton &a = mannequin().skeleton;
    const auto same = matchSameSkeleton(a, a);
    REQUIRE(same);
    CHECK(same->mapping.isIdentity());
    for (int j = 0; j < a.size(); ++j)
        CHECK(same->fromJoint[j] == j);

    Skeleton cm = a; // in centimetres, standing 3 cm lower at rest
    for (Vec3 &t : cm.restTranslations)
        t *= 100;
    cm.restTranslations[0].y() -= 3;
    cm.names[0] = "mixamorig:Hips";
    Skeleton renamed = a;
    renamed.names[0] = "mixamorig:Hips";
    const auto scaled = matchSameSkeleton(renamed, cm);
    REQUIRE(scaled);
    CHECK(scaled->mapping.scale == 100);
    // Linea's BVH export writes "mixamorig_Hips"; Assimp names an End Site "EndSite_<parent>".
    cm.names[0] = "mixamorig_Hips";
    cm.names[cm.find("HeadTop_End")] = "EndSite_Head";
    CHECK(matchSameSkeleton(renamed, cm));
    CHECK(matchSameSkeleton(cm, renamed)); // and back: HeadTop_End is the End Site of Head

    Skeleton longer = a; // a forearm 1 % longer: another rig
    longer.restTranslations[a.find("LeftHand")] *= 1.01;
    CHECK_FALSE(matchSameSkeleton(a, longer));
    Skeleton other = a;
    other.names[a.find("LeftHand")] = "LeftWrist";
    CHECK_FALSE(matchSameSkeleton(a, other));
    Skeleton reparented = a;
    reparented.parents[a.find("LeftShoulder")] = a.find("Spine");
    reparented.restTranslations[a.find("LeftShoulder")] += a.restTranslations[a.find("Spine1")];
    CHECK_FALSE(matchSameSkeleton(a, reparented)); // the same positions, another hierarchy
    Skeleton turned = a;                           // lying down: rest positions turned, not scaled
    turned.restRotations[0] = Quat(Eigen::AngleAxisd(1.5707963, Vec3::UnitX()));
    CHECK_FALSE(matchSameSkeleton(a, turned));
    Skeleton fewer = a;
    fewer.names.pop_back();
    fewer.parents.pop_back();
    fewer.restTranslations.pop_back();
    fewer.restRotations.pop_back();
    CHECK_FALSE(matchSameSkeleton(a, fewer));
}

TEST_CASE("the example jump on the BVH Linea exported of it, in centimetres or metres, keeps every pose on "
          "its strokes")
{
    Project before = jump();
    before.shotCamera = ShotCamera{before.keyframes.front().strokes.front().camera, {1280, 720}};
    for (ExportUnits units : {ExportUnits::Centimetres, ExportUnits::Metres}) {
        Character rig = exportedRig(before, units);
        const double scale = units == ExportUnits::Centimetres ? 100 : 1;
        INFO(unitsName(units) << ": rig root at rest " << rig.skeleton.restTranslations[0].transpose());
        // At rest the rig stands on its toe joints, the mannequin on its soles (2 cm lower).
        CHECK(rig.skeleton.restTranslations[0].y() == Approx(0.93 * scale));
        Project after = before;
        const auto change = changeCharacter(after, &mannequin(), rig, rig.spec);
        REQUIRE(change.ok());
        REQUIRE(change->sameSkeleton); // before the fix: re-solved, the head ~100 px off its stroke
        const WorldMapping m = *change->sameSkeleton;
        CHECK(m.scale == scale);
        // The change places it where the mannequin stood (Project::characterPlacement); the
        // poses keep their height over the floor either way.
        CHECK(rig.skeleton.restTranslations[0].y() == Approx(0.95 * scale));
        CHECK(after.character == rig.spec);
        checkJointsMapped(before, after, mannequin(), rig, m, 1e-5 * rig.height);
        checkStrokesOnPoses(before, after, mannequin(), rig);
        REQUIRE(after.shotCamera); // the shot camera moves with the world, as the strokes' cameras
        CHECK(after.shotCamera->camera.eye == scale * before.shotCamera->camera.eye);
        CHECK(after.shotCamera->camera.target == scale * before.shotCamera->camera.target);
        CHECK(after.shotCamera->viewport.height == before.shotCamera->viewport.height);
        for (size_t k = 0; k < before.keyframes.size(); ++k) {
            const Keyframe &b = before.keyframes[k], &a = after.keyframes[k];
            // Rotations kept bit for bit (both rests are unrotated); end sites renamed.
            REQUIRE(a.pose->rotations.size() == b.pose->rotations.size());
            CHECK(a.pose->rotations.at("Head").coeffs() == b.pose->rotations.at("Head").coeffs());
            CHECK(a.pose->rotations.count("EndSite_Head") == 1);
            CHECK(a.pose->root == scale * b.pose->root);
            REQUIRE(a.basePose.has_value() == b.basePose.has_value());
            REQUIRE(a.contacts.size() == b.contacts.size());
            for (size_t i = 0; i < a.contacts.size(); ++i)
                CHECK(a.contacts[i].position == scale * b.contacts[i].position);
        }
    }
}

TEST_CASE("the same character again changes nothing, and other rest rotations and joint order pose alike")
{
    const Project before = jump();
    Project again = before;
    Character itself = mannequin();
    const auto same = changeCharacter(again, &mannequin(), itself, kMannequinSpec);
    REQUIRE(same.ok());
    CHECK_FALSE(again.characterPlacement); // it stands where it stood
    REQUIRE(same->sameSkeleton);
    CHECK(same->sameSkeleton->isIdentity());
    for (size_t k = 0; k < before.keyframes.size(); ++k) {
        CHECK(again.keyframes[k].pose->root == before.keyframes[k].pose->root);
        CHECK(again.keyframes[k].pose->rotations == before.keyframes[k].pose->rotations);
        CHECK(again.keyframes[k].strokes.front().camera.eye ==
              before.keyframes[k].strokes.front().camera.eye);
    }

    Character turned = turnedRests();
    CHECK(turned.floorOffset != mannequin().floorOffset); // no mesh now: it stands on its toe joints
    Project after = before;
    const auto change = changeCharacter(after, &mannequin(), turned, "turned");
    REQUIRE(change.ok());
    REQUIRE(change->sameSkeleton);
    CHECK(change->sameSkeleton->isIdentity());
    REQUIRE(after.characterPlacement); // placed where the mannequin stood, as tall
    CHECK(turned.skeleton.restTranslations[0].y() == Approx(0.95));
    CHECK(turned.height == mannequin().height);
    checkJointsMapped(before, after, mannequin(), turned, *change->sameSkeleton, 1e-9);
    checkStrokesOnPoses(before, after, mannequin(), turned);
}

TEST_CASE(
    "a rig with other proportions or other extremities is another rig, and its strokes are solved again")
{
    Project project = jump();
    Character longer = mannequin();
    longer.skeleton.restTranslations[longer.skeleton.find("LeftLeg")] *= 1.05;
    REQUIRE(finishCharacter(longer).ok());
    const Project before = project;
    const auto change = changeCharacter(project, &mannequin(), longer, "longer");
    REQUIRE(change.ok());
    CHECK_FALSE(change->sameSkeleton);
    CHECK(project.keyframes[1].pose->rotations != before.keyframes[1].pose->rotations); // solved again

    // The same skeleton with the left hand's extremity moved up the arm: strokes mean other lines.
    Character otherHand = mannequin();
    REQUIRE(finishCharacter(otherHand, {{"left_hand", "LeftForeArm"}}).ok());
    CHECK(matchSameSkeleton(mannequin().skeleton, otherHand.skeleton));
    CHECK_FALSE(matchSameCharacter(mannequin(), otherHand));
    Character unknown = mannequin();
    project.characterPlacement = CharacterPlacement{0.5, 2}; // of the rig the project was on
    CHECK_FALSE(changeCharacter(project, nullptr, unknown, kMannequinSpec)->sameSkeleton);
    CHECK_FALSE(project.characterPlacement); // another rig stands on its own lowest point
}

namespace {

/** Keyframe `index`'s joints, seen through its last stroke's camera, after replaying its strokes. */
std::vector<Vec2> replayedPixels(Project project, const Character &character, int index)
{
    StrokeSolver solver(projectSolveOptions(project));
    REQUIRE(replayKeyframe(project, character, index, solver).ok());
    const Skeleton &sk = character.skeleton;
    const Keyframe &key = project.keyframes[index];
    const Stroke &last = key.strokes.back();
    std::vector<Vec2> pixels;
    for (const Vec3 &p : worldPositions(sk, toPose(sk, *key.pose)))
        pixels.push_back(projectToPixels(last.camera, last.viewport, p));
    return pixels;
}

double farthest(const std::vector<Vec2> &a, const std::vector<Vec2> &b, const std::vector<int> &bOfA)
{
    double worst = 0;
    for (size_t j = 0; j < a.size(); ++j)
        worst = std::max(worst, (a[j] - b[bOfA[j]]).norm());
    return worst;
}

/**
 * Whether replaying key `index` on the mannequin is a knife edge of the solver itself: its bones
 * 1e-12 of their length longer or shorter move a joint more than 1e-3 px. A rig read back from a
 * file in floats cannot replay such a key as the mannequin does, whatever the change carries over.
 * (The jump's key at frame 40 was one with the floor on until 2026-12-21: its first stroke stopped
 * at the iteration cap, unconverged, and ended 25 px elsewhere when its bones changed by 1e-15. It
 * converges now. Since the joint limits (issue 27), two keys (the landing, key 3) are ones at the precision of a
 * float file: a nudge of 1e-7, as between the rig in centimetres and in metres, moves its replay
 * 0.24 px, as the limits' hinge fix and the foot guard after it switch on or not. The nudge is
 * 1e-7 and the test asks for three keys of five: a known gap, docs/solver.md "Joint limits".)
 */
bool knifeEdge(const Project &project, int index)
{
    Character nudged = mannequin();
    int j = 0;
    for (Vec3 &t : nudged.skeleton.restTranslations)
        t *= 1 + 1e-7 * ((j++ % 3) - 1);
    std::vector<int> same(mannequin().skeleton.names.size());
    std::iota(same.begin(), same.end(), 0);
    return farthest(replayedPixels(project, nudged, index), replayedPixels(project, mannequin(), index), same) >
           1e-3;
}

/** Checks each key's replay on `rig` against the mannequin's (knife edges left out); how many were compared. */
int checkReplaysAlike(const Project &onMannequin, const Project &onRig, const Character &rig)
{
    const auto match = matchSameSkeleton(mannequin().skeleton, rig.skeleton);
    REQUIRE(match);
    int compared = 0;
    for (int index = 0; index < int(onMannequin.keyframes.size()); ++index) {
        if (knifeEdge(onMannequin, index))
            continue;
        const double worst = farthest(replayedPixels(onRig, rig, index),
                                      replayedPixels(onMannequin, mannequin(), index), match->fromJoint);
        INFO("key " << index << ": a joint of the rig's replay is " << worst << " px from the mannequin's");
        CHECK(worst < 1e-3);
        ++compared;
    }
    return compared;
}

} // namespace

TEST_CASE("after a change to the same rig in centimetres or metres, replaying a key's strokes solves as "
          "before, with the floor on or off, and after a save and open")
{
    // Undoing a stroke, or a later edit, replays the key's strokes on the new rig: the solve is in
    // pixels and the floor stays the floor. With the floor on, feet are planted at their standing
    // height: the rig (no mesh, on its toe joints at rest) is placed where the mannequin stood on
    // its soles, 2 cm higher, and counts its height as the mannequin's (before that: 2-100 px off).
    const auto dir = std::filesystem::temp_directory_path() / ("linea-samerig-replay-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    for (bool floor : {true, false})
        for (ExportUnits units : {ExportUnits::Centimetres, ExportUnits::Metres}) {
            INFO((floor ? "floor on, " : "floor off, ") << unitsName(units));
            Project project = jump();
            project.floor = floor;
            const auto bvh = dir / (std::string("jump-") + unitsName(units) + ".bvh");
            exportBvh(project, mannequin(), units, bvh);
            auto loaded = loadCharacter(bvh.string(), {});
            REQUIRE(loaded.ok());
            Character rig = std::move(loaded.value());
            CHECK(rig.skeleton.restTranslations[0].y() == Approx(0.93 * (units == ExportUnits::Metres ? 1 : 100)));
            Project changed = project;
            REQUIRE(changeCharacter(changed, &mannequin(), rig, rig.spec).ok());
            CHECK(checkReplaysAlike(project, changed, rig) >= 3); // of 5 keys
            const double scale = units == ExportUnits::Metres ? 1 : 100;
            CHECK(rig.skeleton.restTranslations[0].y() == Approx(0.95 * scale));
            CHECK(rig.height == Approx(mannequin().height * scale));
            REQUIRE(changed.characterPlacement);

            // The file keeps the placement: the project opens on the rig placed so again.
            const auto file = dir / "changed.linea";
            REQUIRE(saveProject(changed, file).ok());
            auto reopened = loadProject(file);
            REQUIRE(reopened.ok());
            REQUIRE(reopened->characterPlacement);
            auto again = loadProjectCharacter(*reopened, dir);
            REQUIRE(again.ok());
            CHECK(again->skeleton.restTranslations[0].y() == rig.skeleton.restTranslations[0].y());
            CHECK(again->height == rig.height);
            CHECK(checkReplaysAlike(project, *reopened, *again) >= 3);

            // The file again, on the placed rig: placed alike (the placement follows the rig it was on).
            Project twice = changed;
            auto fresh = loadCharacter(bvh.string(), {});
            REQUIRE(fresh.ok());
            const auto second = changeCharacter(twice, &rig, *fresh, rig.spec);
            INFO((second ? std::string() : second.message()));
            REQUIRE(second.ok());
            REQUIRE(second->sameSkeleton);
            REQUIRE(twice.characterPlacement);
            CHECK(twice.characterPlacement->floorOffset == Approx(changed.characterPlacement->floorOffset));
            CHECK(twice.characterPlacement->height == changed.characterPlacement->height);

            // Back to the mannequin: the same skeleton again, standing where it always stood.
            Project back = changed;
            Character itself = mannequin();
            const auto home = changeCharacter(back, &rig, itself, kMannequinSpec);
            REQUIRE(home.ok());
            CHECK(home->sameSkeleton);
            CHECK_FALSE(back.characterPlacement);
        }
    std::filesystem::remove_all(dir);
}

namespace {

/** The mannequin with eyes beside its head's end: three leaves under the head, none alone. */
Character withEyes()
{
    Character c = mannequin();
    const int head = c.skeleton.find("Head");
    c.skeleton.addJoint("LeftEye", head, Vec3(0.03, 0.08, 0.09), Quat::Identity());
    c.skeleton.addJoint("RightEye", head, Vec3(-0.03, 0.08, 0.09), Quat::Identity());
    REQUIRE(finishCharacter(c).ok());
    return c;
}

} // namespace

TEST_CASE("a rig with leaves beside other leaves, exported to BVH and imported again, is the same skeleton "
          "and keeps every pose")
{
    // A leaf beside siblings is written as a JOINT with an End Site repeating its offset (BVH
    // wants an End Site; the Maya script puts the joint at it); the import used to make that stub
    // one more joint, EndSite_<leaf>, so the rig came back as another rig and was re-solved.
    const Character eyes = withEyes();
    Project before = jump();
    for (Keyframe &key : before.keyframes) // the eyes look somewhere on every key
        key.pose->rotations["LeftEye"] = Quat(Eigen::AngleAxisd(0.1 * key.frame, Vec3::UnitY())).normalized();
    for (ExportUnits units : {ExportUnits::Centimetres, ExportUnits::Metres}) {
        INFO(unitsName(units));
        Character rig = exportedRig(before, units, eyes);
        REQUIRE(rig.skeleton.size() == eyes.skeleton.size()); // before the fix: 3 more (EndSite_LeftEye, ...)
        const auto match = matchSameSkeleton(eyes.skeleton, rig.skeleton);
        REQUIRE(match);
        for (int j = 0; j < rig.skeleton.size(); ++j) {
            const int f = match->fromJoint[j];
            INFO(rig.skeleton.names[j] << " is " << eyes.skeleton.names[f]);
            CHECK((rig.skeleton.names[j] == eyes.skeleton.names[f] ||
                   rig.skeleton.names[j] == "EndSite_" + eyes.skeleton.names[eyes.skeleton.parents[f]]));
        }
        CHECK(rig.skeleton.find("LeftEye") >= 0);
        CHECK(rig.skeleton.find("EndSite_LeftEye") < 0);
        CHECK(rig.skeleton.find("HeadTop_End") >= 0); // beside the eyes: a joint of its own name
        Project after = before;
        const auto change = changeCharacter(after, &eyes, rig, rig.spec);
        REQUIRE(change.ok());
        REQUIRE(change->sameSkeleton);
        checkJointsMapped(before, after, eyes, rig, *change->sameSkeleton, 1e-5 * rig.height);
        checkStrokesOnPoses(before, after, eyes, rig);
        for (size_t k = 0; k < before.keyframes.size(); ++k)
            CHECK(after.keyframes[k].pose->rotations.at("LeftEye").coeffs() ==
                  before.keyframes[k].pose->rotations.at("LeftEye").coeffs());
    }
}

namespace {

/** The pixel box of every keyframe's joints seen through the project's shot camera. */
Eigen::AlignedBox2d shotBox(const Project &project, const Character &character)
{
    const ShotCamera &shot = *project.shotCamera;
    Eigen::AlignedBox2d box;
    for (const Keyframe &key : project.keyframes)
        if (key.pose)
            for (const Vec3 &p : worldPositions(character.skeleton, toPose(character.skeleton, *key.pose)))
                box.extend(projectToPixels(shot.camera, shot.viewport, p));
    return box;
}

} // namespace

/** The mannequin's skeleton `scale` times as large, without its mesh, one shin 5 % longer: another rig. */
Character largerRig(double scale)
{
    Character c = mannequin();
    c.meshes.clear();
    for (Vec3 &t : c.skeleton.restTranslations)
        t *= scale;
    c.skeleton.restTranslations[c.skeleton.find("LeftLeg")] *= 1.05;
    c.spec = "larger";
    REQUIRE(finishCharacter(c).ok());
    return c;
}

TEST_CASE("a change to a rig of another size scales the views with it, so the shot frames it alike", "[shot]")
{
    Project project = jump();
    project.shotCamera = ShotCamera{project.keyframes.front().strokes.front().camera, {1280, 720}};
    const Eigen::AlignedBox2d before = shotBox(project, mannequin());
    const Camera &was = project.shotCamera->camera;

    for (double factor : {1.5, 3.0}) {
        Character larger = largerRig(factor);
        Project changed = project;
        REQUIRE(changeCharacter(changed, &mannequin(), larger, larger.spec).ok());
        REQUIRE(changed.shotCamera);
        const double s = larger.height / mannequin().height;
        const Camera &now = changed.shotCamera->camera;
        CHECK((now.eye - s * was.eye).norm() < 1e-12 * larger.height); // about the origin
        CHECK((now.target - s * was.target).norm() < 1e-12 * larger.height);
        CHECK(now.up == was.up);
        CHECK(now.fovDeg == was.fovDeg);
        CHECK(changed.shotCamera->viewport.width == 1280);
        const Stroke &stroke = changed.keyframes.front().strokes.front();
        CHECK((stroke.camera.eye - s * project.keyframes.front().strokes.front().camera.eye).norm() <
              1e-12 * larger.height);
        CHECK(stroke.points == project.keyframes.front().strokes.front().points); // the same pixels

        const Eigen::AlignedBox2d after = shotBox(changed, larger);
        Project kept = changed; // the views as they were, the poses solved from the scaled ones
        kept.shotCamera = project.shotCamera;
        const Eigen::AlignedBox2d unfitted = shotBox(kept, larger);
        INFO("scale " << s << "; height in the shot: mannequin " << before.sizes().y() << " px, larger rig "
                      << after.sizes().y() << " px (shot kept: " << unfitted.sizes().y() << " px); centre "
                      << before.center().transpose() << " -> " << after.center().transpose());
        CHECK(after.sizes().y() == Approx(before.sizes().y()).epsilon(0.1));
        CHECK((after.center() - before.center()).norm() < 0.05 * 720);
        CHECK_FALSE(unfitted.sizes().y() == Approx(before.sizes().y()).epsilon(0.2));
    }

    // The same height, or an unknown old rig: the views stay as they were.
    Project same = project;
    scaleViews(same, mannequin(), mannequin());
    CHECK(same.shotCamera->camera.eye == was.eye);
    Project unknown = project;
    Character unknownRig = largerRig(1.5);
    REQUIRE(changeCharacter(unknown, nullptr, unknownRig, "larger").ok());
    CHECK(unknown.shotCamera->camera.eye == was.eye);
}
