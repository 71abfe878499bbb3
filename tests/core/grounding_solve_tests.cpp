// Issue 13's solver half: the floor as a limit of problem (1), feet and hands that touch the floor
// when a stroke starts planted (two-bone IK after the line's solve), pins held, and a stroke drawn
// far from the character refused. Mannequin (rest pose standing on the floor, 1.75 high), front view.
#include "anim/contacts.h"
#include "anim/footlock.h"
#include "anim/posedata.h"
#include "eval/bendcases.h"
#include "project/projectio.h"
#include "solve/bodylinechoice.h"
#include "solve/strokehistory.h"
#include "solvetestutil.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace linea;
using namespace linea::test;

namespace {

double lowest(const std::vector<Vec3> &world, const std::vector<int> &joints)
{
    double y = 1e9;
    for (int j : joints)
        y = std::min(y, world[j].y());
    return y;
}

std::vector<int> footJoints(const Skeleton &sk, const std::string &side)
{
    return {sk.find(side + "Foot"), sk.find(side + "ToeBase"), sk.find(side + "Toe_End")};
}

/** A stroke through `line`'s joints of `target`, from the front camera. */
Stroke strokeThrough(const Character &ch, const Pose &target, const char *line, const char *asked = nullptr)
{
    const std::vector<Vec2> drawn =
        test::linePixels(ch.skeleton, target, *ch.findBodyLine(line), frontCamera(), testViewport());
    return makeStroke(drawThrough(drawn, {}), frontCamera(), testViewport(), asked ? asked : line);
}

/** `pose` moved up or down so that the lowest of `joints` is on the floor. */
Pose grounded(const Skeleton &sk, Pose pose, const std::vector<int> &joints)
{
    pose.root.y() -= lowest(worldPositions(sk, pose), joints);
    return pose;
}

} // namespace

TEST_CASE("Fig. 4's S from the head to the left foot keeps both feet on the floor and the right one planted",
          "[solver][grounding]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const double h = ch.height;
    const Pose rest = Pose::rest(sk);
    const auto restWorld = worldPositions(sk, rest);
    REQUIRE(lowest(restWorld, footJoints(sk, "Left")) == Approx(lowest(restWorld, footJoints(sk, "Right"))));
    const Pose target = grounded(sk,
                                 viewPlanePose(sk, viewingPlaneAxis(frontCamera()),
                                               {{"Spine", 0.18}, {"Spine1", 0.15}, {"Neck", 0.12},
                                                {"LeftUpLeg", -0.12}, {"LeftLeg", 0.1}}),
                                 footJoints(sk, "Left"));
    StrokeSolver solver;
    Pose solved;
    auto r = solver.solve(ch, strokeThrough(ch, target, "head-left_foot", "auto"), rest, "", solved);
    REQUIRE(r.ok());
    CHECK(r->result.bodyLine == "head-left_foot");
    const auto world = worldPositions(sk, solved);
    const double restSole = lowest(restWorld, footJoints(sk, "Left"));
    for (const char *side : {"Left", "Right"}) {
        INFO(side << " foot's lowest joint " << 100 * (lowest(world, footJoints(sk, side)) - restSole) / h
                  << " % of the height above where it stood");
        CHECK(std::abs(lowest(world, footJoints(sk, side)) - restSole) <= 0.01 * h);
    }
    for (int j : footJoints(sk, "Right"))
        CHECK((world[j] - restWorld[j]).norm() <= 0.01 * h);
    CHECK(std::find(r->result.contacts.begin(), r->result.contacts.end(), "RightFoot") != r->result.contacts.end());
}

TEST_CASE("an upper-body C from the head to the left hand leaves both feet where they stood", "[solver][grounding]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Pose rest = Pose::rest(sk);
    const auto restWorld = worldPositions(sk, rest);
    const Pose target = viewPlanePose(sk, viewingPlaneAxis(frontCamera()),
                                      {{"Spine", 0.2}, {"Spine1", 0.2}, {"LeftArm", 0.9}, {"LeftForeArm", 0.4}});
    for (bool floor : {true, false}) {
        SolveOptions options;
        options.floor = floor;
        StrokeSolver solver(options);
        Pose solved;
        auto r = solver.solve(ch, strokeThrough(ch, target, "head-left_hand"), rest, "", solved);
        REQUIRE(r.ok());
        const auto world = worldPositions(sk, solved);
        double slide = 0;
        for (const char *side : {"Left", "Right"})
            for (int j : footJoints(sk, side))
                slide = std::max(slide, (world[j] - restWorld[j]).norm() / ch.height);
        INFO("floor " << floor << ": worst foot slide " << 100 * slide << " % of the height");
        if (floor)
            CHECK(slide <= 0.01);
        else
            CHECK(r->result.contacts.empty()); // no floor, no contacts: the feet ride with the hips
    }
}

TEST_CASE("no solved joint goes under the floor, and a foot drawn under it lands on it", "[solver][grounding]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const double h = ch.height;
    // The solver's test generator: bends of every line from every side, some of them under the floor.
    BendCaseOptions raw;
    raw.aboveFloor = false; // as drawn, feet and hands under the floor included
    const std::vector<BendCase> cases = makeBendCases(ch, 60, 77u, raw);
    int underWithout = 0;
    for (bool floor : {true, false}) {
        SolveOptions options;
        options.floor = floor;
        StrokeSolver solver(options);
        int under = 0;
        double deepest = 0;
        for (const BendCase &c : cases) {
            Stroke stroke = c.stroke;
            stroke.bodyLine = ch.bodyLines[c.line].id;
            Pose solved;
            REQUIRE(solver.solve(ch, stroke, c.start, "", solved).ok());
            double y = 0;
            for (const Vec3 &p : worldPositions(sk, solved))
                y = std::min(y, p.y());
            deepest = std::min(deepest, y / h);
            under += y < -0.02 * h;
        }
        INFO("floor " << floor << ": " << under << " of " << cases.size() << " solves put a joint > 2 % h under the floor"
                      << " (deepest " << 100 * deepest << " %)");
        if (floor) {
            CHECK(under == 0);
            CHECK(deepest >= -0.005);
        } else {
            underWithout = under;
        }
    }
    CHECK(underWithout > 0); // the generator does draw strokes under the floor: the test can fail

    // The left foot's end drawn 10 % of the height under the floor.
    const Pose sunk = [&] {
        Pose p = Pose::rest(sk);
        p.root.y() -= 0.1 * h;
        return p;
    }();
    StrokeSolver solver;
    Pose solved;
    REQUIRE(solver.solve(ch, strokeThrough(ch, sunk, "head-left_foot"), Pose::rest(sk), "", solved).ok());
    const auto world = worldPositions(sk, solved);
    CHECK(lowest(world, footJoints(sk, "Left")) >= -0.005 * h);
    CHECK(lowest(world, footJoints(sk, "Left")) <= 0.01 * h + lowest(worldPositions(sk, Pose::rest(sk)), footJoints(sk, "Left")));
}

TEST_CASE("a secondary leg drawn to the floor from a lowered hip folds at the knee and does not bow sideways",
          "[solver][grounding]")
{
    // Boxing_Toes in the reach protocol: the line of action leaves the other hip lower than the
    // drawing's, and the secondary stroke down that leg asks for more leg than there is room for
    // above the floor. Turning about the view axis, the floor's solve bowed the knee sideways off
    // the drawn leg; a knee folds forwards, unseen from the front.
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const double h = ch.height;
    const Vec3 axis = viewingPlaneAxis(frontCamera());
    // Start: hips 5 % of the height lower, the right leg bent under them (its foot where it stood),
    // the left leg swung out sideways clear of the floor.
    Pose start = viewPlanePose(sk, axis, {{"LeftUpLeg", 0.55}});
    start.root.y() -= 0.05 * h;
    const auto restWorld = worldTransforms(sk, Pose::rest(sk));
    for (const Limb &limb : humanoidLimbs(ch))
        if (limb.extremity == Extremity::RightFoot)
            plantLimb(sk, limb, restWorld[limb.end], start);
    REQUIRE(lowest(worldPositions(sk, start), footJoints(sk, "Left")) > 0.02 * h);
    // Drawn: the left leg hanging straight from the lowered hip, its foot under the floor.
    Pose drawn = start;
    drawn.rotations[sk.find("LeftUpLeg")] = Quat::Identity();
    Stroke stroke = strokeThrough(ch, drawn, "head-left_foot");
    stroke.kind = StrokeKind::Secondary;
    StrokeSolver solver;
    Pose solved;
    auto r = solver.solve(ch, stroke, start, "head-right_foot", solved);
    REQUIRE(r.ok());
    REQUIRE(r->result.bodyLine == "head-left_foot");
    const auto world = worldPositions(sk, solved), drawnWorld = worldPositions(sk, drawn),
               startWorld = worldPositions(sk, start);
    const std::vector<double> standing = footStandingHeights(ch);
    for (int j = 0; j < sk.size(); ++j)
        CHECK(world[j].y() >= standing[j] - 0.005 * h);
    const int knee = sk.find("LeftLeg");
    INFO("knee " << 100 * (world[knee].x() - drawnWorld[knee].x()) / h
                 << " % of the height beside the drawn leg, "
                 << 100 * (world[knee].z() - startWorld[knee].z()) / h << " % forward of where it was");
    CHECK(std::abs(world[knee].x() - drawnWorld[knee].x()) <= 0.01 * h);
    CHECK(world[knee].z() - startWorld[knee].z() > 0.02 * h);
}

TEST_CASE("a pinned hand stays where it was pinned while the line moves the body", "[solver][grounding]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Pose rest = Pose::rest(sk);
    const auto restWorld = worldPositions(sk, rest);
    const int hand = sk.find("RightHand");
    const Pose target = viewPlanePose(sk, viewingPlaneAxis(frontCamera()), {{"Spine", 0.3}, {"Spine1", 0.25}});
    Stroke stroke = strokeThrough(ch, target, "head-left_foot");
    const Vec3 pin = restWorld[hand] + Vec3(0.05, 0.1, 0);
    stroke.pins = {{"RightHand", pin}};
    StrokeSolver solver;
    Pose solved;
    REQUIRE(solver.solve(ch, stroke, rest, "", solved).ok());
    const auto world = worldPositions(sk, solved);
    CHECK((world[hand] - pin).norm() <= 0.01 * ch.height);
    // Without the pin the bend carries the hand away.
    stroke.pins.clear();
    REQUIRE(solver.solve(ch, stroke, rest, "", solved).ok());
    CHECK((worldPositions(sk, solved)[hand] - pin).norm() > 0.05 * ch.height);
}

TEST_CASE("a line drawn over a jump lifts the planted foot with the body, a pin or a sideways pull keeps it",
          "[solver][grounding]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const double h = ch.height;
    const Pose rest = Pose::rest(sk);
    const auto restWorld = worldPositions(sk, rest);
    const std::vector<int> right = footJoints(sk, "Right");
    const Pose bent = viewPlanePose(sk, viewingPlaneAxis(frontCamera()), {{"Spine", 0.15}, {"LeftUpLeg", -0.1}});
    auto solveShifted = [&](const Vec3 &shift, bool pinFoot) {
        Pose target = bent;
        target.root += shift;
        Stroke stroke = strokeThrough(ch, target, "head-left_foot");
        if (pinFoot)
            stroke.pins = {{"RightFoot", restWorld[sk.find("RightFoot")]}};
        StrokeSolver solver;
        Pose solved;
        auto r = solver.solve(ch, stroke, rest, "", solved);
        REQUIRE(r.ok());
        return std::pair(worldPositions(sk, solved), r->result.contacts);
    };
    // A third of the height up: nobody's leg reaches the floor from there.
    const auto [jumped, jumpContacts] = solveShifted(Vec3(0, 0.3 * h, 0), false);
    INFO("the right foot rose by " << 100 * (lowest(jumped, right) - lowest(restWorld, right)) / h << " % of the height");
    CHECK(lowest(jumped, right) - lowest(restWorld, right) > 0.2 * h);
    CHECK(std::find(jumpContacts.begin(), jumpContacts.end(), "RightFoot") == jumpContacts.end());
    // The user's pin holds whatever the stroke asks.
    const auto [pinned, pinContacts] = solveShifted(Vec3(0, 0.3 * h, 0), true);
    CHECK((pinned[sk.find("RightFoot")] - restWorld[sk.find("RightFoot")]).norm() <= 0.01 * h);
    // A little higher than the legs reach (2 % of the height) keeps the foot planted: only a lift
    // past the release margin lets go.
    const auto [raised, raisedContacts] = solveShifted(Vec3(0, 0.02 * h, 0), false);
    for (int j : right)
        CHECK((raised[j] - restWorld[j]).norm() <= 0.01 * h);
    // Pulled sideways, the body leans and the foot stays where it stood.
    const auto [pulled, pulledContacts] = solveShifted(Vec3(0.15 * h, 0, 0), false);
    for (int j : right)
        CHECK((pulled[j] - restWorld[j]).norm() <= 0.01 * h);
}

TEST_CASE("a stroke drawn in empty space beside the character is refused, not solved", "[solver][grounding]")
{
    const Character ch = makeMannequin();
    std::vector<Vec2> far;
    for (int i = 0; i <= 20; ++i)
        far.push_back({2800.0 + 2.0 * i, 100.0 + 25.0 * i}); // far right, outside the body's reach
    // The character is ~410 px high here, centred at x = 1500: this line is 1300 px beside it.
    StrokeSolver solver;
    Pose solved;
    Stroke stroke = makeStroke(far, frontCamera(), Viewport{3000, 720}, "auto");
    auto r = solver.solve(ch, stroke, Pose::rest(ch.skeleton), "", solved);
    REQUIRE_FALSE(r.ok());
    CHECK(r.message().find("too far from the character") != std::string::npos);
}

TEST_CASE("a hand on the floor when a stroke starts is planted like a foot", "[solver][grounding]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const double h = ch.height;
    const Vec3 axis = viewingPlaneAxis(sideCamera());
    const std::vector<int> hand = {sk.find("RightHand"), sk.find("RightHand_End")};
    const std::vector<int> feet = {sk.find("LeftFoot"),  sk.find("LeftToeBase"),  sk.find("LeftToe_End"),
                                   sk.find("RightFoot"), sk.find("RightToeBase"), sk.find("RightToe_End")};
    const double sole = lowest(worldPositions(sk, Pose::rest(sk)), feet);
    // A crouch, leaning forward, the right arm hanging straight down, deeper until its fingertips
    // touch the floor; the feet stay flat on it.
    auto crouch = [&](double t, double lean) {
        std::map<std::string, double> angles = {{"Spine", -lean * t}, {"Spine1", -0.3 * t}, {"Neck", 0.4 * t}};
        for (const std::string side : {"Left", "Right"}) {
            angles[side + "UpLeg"] = t;
            angles[side + "Leg"] = -2 * t;
            angles[side + "Foot"] = t;
        }
        Pose pose = viewPlanePose(sk, axis, angles);
        const int arm = sk.find("RightArm"), forearm = sk.find("RightForeArm");
        const Quat armWorld = worldTransforms(sk, pose)[arm].rotation;
        pose.rotations[arm] =
            Quat::FromTwoVectors(sk.restTranslations[forearm], armWorld.conjugate() * Vec3(0, -1, 0));
        return grounded(sk, pose, feet);
    };
    double lo = 0.6, hi = 1.6;
    REQUIRE(lowest(worldPositions(sk, crouch(hi, 0.5)), hand) < sole);
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (lowest(worldPositions(sk, crouch(mid, 0.5)), hand) > sole ? lo : hi) = mid;
    }
    const Pose start = crouch(hi, 0.5);
    const auto startWorld = worldPositions(sk, start);
    REQUIRE(std::abs(lowest(startWorld, hand) - sole) < 1e-6);
    // From the side, a stroke that lifts the chest: the body moves, the hand has to stay.
    const Pose target = crouch(hi, 0.3);
    const Stroke stroke =
        makeStroke(drawThrough(test::linePixels(sk, target, *ch.findBodyLine("head-left_foot"),
                                                   sideCamera(), testViewport()),
                               {}),
                   sideCamera(), testViewport(), "head-left_foot");
    double driftWithout = 0;
    for (bool floor : {true, false}) {
        SolveOptions options;
        options.floor = floor;
        StrokeSolver solver(options);
        Pose solved;
        auto r = solver.solve(ch, stroke, start, "", solved);
        REQUIRE(r.ok());
        const auto world = worldPositions(sk, solved);
        double drift = 0;
        for (int j : hand)
            drift = std::max(drift, (world[j] - startWorld[j]).norm() / h);
        std::string planted;
        for (const std::string &name : r->result.contacts)
            planted += name + " ";
        INFO("floor " << floor << ": the right hand moved " << 100 * drift << " % of the height; planted " << planted);
        if (floor) {
            CHECK(std::find(r->result.contacts.begin(), r->result.contacts.end(), "RightHand_End") !=
                  r->result.contacts.end());
            CHECK(drift <= 0.01);
            for (int j : footJoints(sk, "Right"))
                CHECK((world[j] - startWorld[j]).norm() <= 0.01 * h);
        } else {
            driftWithout = drift;
        }
    }
    INFO("without the floor the hand moves " << 100 * driftWithout << " % of the height");
    CHECK(driftWithout > 0.03); // without contacts the chest carries the hand away: the test can fail
}

TEST_CASE("legs drawn down to the floor from the side land their feet flat (the example jump)", "[solver][grounding]")
{
    // A line of action drawn down a leg ends on the floor; hip to toes is longer than that
    // wherever the foot turns forward, and the solve used to fold the foot back up: the ankle on
    // the floor (the heel under it), the toes 9-14 cm in the air, on every grounded key; in the
    // air (take-off, the tuck) the toes folded up towards the shin.
    auto project = loadProject(LINEA_SOURCE_DIR "/resources/examples/jump.linea");
    REQUIRE(project.ok());
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    REQUIRE(solveKeyframes(*project, ch).ok());
    const std::vector<double> standing = footStandingHeights(ch);
    const auto rest = worldPositions(sk, Pose::rest(sk));
    auto shinToFoot = [&](const std::vector<Vec3> &w, const std::vector<int> &foot) {
        const Vec3 shin = w[foot[0]] - w[sk.parents[foot[0]]], toes = w[foot[1]] - w[foot[0]];
        return std::acos(std::clamp(shin.normalized().dot(toes.normalized()), -1.0, 1.0));
    };
    int grounded = 0;
    for (const Keyframe &key : project->keyframes) {
        const auto world = worldPositions(sk, toPose(sk, *key.pose));
        for (const char *side : {"Left", "Right"}) {
            const std::vector<int> foot = footJoints(sk, side);
            CAPTURE(key.frame, side);
            CHECK(world[foot[0]].y() >= standing[foot[0]] - 0.005 * ch.height); // no heel through the floor
            // An ankle bends the toes up towards the shin by 20 degrees past rest at most.
            CHECK(shinToFoot(world, foot) <= shinToFoot(rest, foot) + 20.5 * std::acos(-1.0) / 180);
            if (world[foot[0]].y() > standing[foot[0]] + 0.01 * ch.height)
                continue; // a foot in the air
            ++grounded;
            for (int j : foot) {
                INFO(sk.names[j] << " " << 100 * (world[j].y() - standing[j]) / ch.height
                                 << " % of the height above where it stands");
                CHECK(std::abs(world[j].y() - standing[j]) <= 0.01 * ch.height);
            }
        }
    }
    CHECK(grounded >= 4); // the crouch and the landing, both feet
}
