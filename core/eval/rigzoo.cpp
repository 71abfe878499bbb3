// A zoo of generated humanoids (issue 26): skeletons built from a seed in the character's world
// (Y up, facing +Z, left on +X), named after the conventions users bring, their truth recorded.
#include "eval/rigzoo.h"

#include "eval/rigzoonames.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace linea {

namespace {

using Side = ZooSide;

/** A uniform number in [lo, hi) from the generator's raw output (std's distributions vary by library). */
double uniform(std::mt19937 &rng, double lo, double hi)
{
    return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
}

int pick(std::mt19937 &rng, int count)
{
    return static_cast<int>(rng() % static_cast<unsigned>(count));
}

enum Segment { Thigh, Calf, Ankle, Toe, Spine, Neck, Head, Clavicle, UpperArm, ForeArm, Hand, HipWidth };
constexpr double kBase[12] = {0.43, 0.41, 0.08, 0.13, 0.52, 0.10, 0.19, 0.15, 0.28, 0.26, 0.17, 0.09};

/** Joints added at world positions; rest translations are the offsets from their parents. */
class Builder
{
public:
    Builder(const ZooSpec &spec) : mSpec(spec), mNames(spec.naming) {}

    int add(const ZooJointRole &role, int parent, const Vec3 &world)
    {
        const Vec3 p = world * mSpec.scale;
        const int j =
            mSkeleton.addJoint(mNames.name(role), parent, parent < 0 ? p : Vec3(p - mWorld[parent]));
        mWorld.push_back(p);
        return j;
    }
    /** A joint named outright, at a position already in the rig's units (Rigify's controls). */
    int addNamed(const std::string &name, int parent, int at)
    {
        const Vec3 p = mWorld[at];
        const int j = mSkeleton.addJoint(name, parent, parent < 0 ? p : Vec3(p - mWorld[parent]));
        mWorld.push_back(p);
        return j;
    }
    double len(Segment s) const { return kBase[s] * mSpec.proportions[s]; }
    const ZooSpec &spec() const { return mSpec; }
    const ZooNames &names() const { return mNames; }
    Skeleton &skeleton() { return mSkeleton; }

private:
    ZooSpec mSpec;
    ZooNames mNames;
    Skeleton mSkeleton;
    std::vector<Vec3> mWorld;
};

struct Truth {
    int root = -1;
    std::array<int, kExtremityCount> extremities{-1, -1, -1, -1, -1};
};

void addEnd(Builder &b, ZooRole role, Side side, int finger, int parent, const Vec3 &at)
{
    b.add({role, side, finger}, parent, at);
}

int addLeg(Builder &b, int parent, const Vec3 &hips, Side side, Truth &truth)
{
    const ZooSpec &spec = b.spec();
    const double s = side == Side::Left ? 1 : -1;
    const bool perSideCarrier = b.names().legCarrierPerSide();
    if (perSideCarrier)
        parent = b.add({ZooRole::LegCarrier, side}, parent, hips);
    const Vec3 hip = hips + Vec3(s * b.len(HipWidth), -0.04, 0);
    const Vec3 knee = hip + Vec3(0, -b.len(Thigh), 0.015);
    const Vec3 ankle = knee + Vec3(0, -b.len(Calf), -0.015);
    const int thigh = b.add({ZooRole::Thigh, side}, parent, hip);
    if (spec.twistLeaves)
        b.add({ZooRole::ThighTwist, side}, thigh, 0.5 * (hip + knee));
    const int calf = b.add({ZooRole::Calf, side}, thigh, knee);
    if (spec.twistLeaves)
        b.add({ZooRole::CalfTwist, side}, calf, 0.5 * (knee + ankle));
    const int foot = b.add({ZooRole::Foot, side}, calf, ankle);
    const double a = b.len(Ankle);
    if (spec.toes) {
        const Vec3 toe = ankle + Vec3(0, -0.75 * a, b.len(Toe));
        const int t = b.add({ZooRole::Toe, side}, foot, toe);
        if (spec.endSites)
            addEnd(b, ZooRole::ToeEnd, side, 0, t, toe + Vec3(0, -0.25 * a, 0.45 * b.len(Toe)));
    }
    if (spec.heel)
        b.add({ZooRole::Heel, side}, foot, ankle + Vec3(0, -a, -0.06));
    truth.extremities[static_cast<int>(side == Side::Left ? Extremity::LeftFoot : Extremity::RightFoot)] =
        foot;
    return foot;
}

void addFingers(Builder &b, int hand, const Vec3 &wrist, const Vec3 &dir, Side side)
{
    const ZooSpec &spec = b.spec();
    const double h = b.len(Hand);
    const double phalanx[3] = {0.22 * h, 0.15 * h, 0.12 * h};
    const double lateral[5] = {0.035, 0.03, 0.01, -0.01, -0.03}; // forward (+Z) across the palm
    const int fingers[5] = {0, 1, 2, 3, 4};
    for (int i = 0; i < spec.fingers; ++i) {
        const int f = fingers[i];
        Vec3 along = dir;
        Vec3 base = wrist + dir * (0.45 * h) + Vec3(0, 0, lateral[f]);
        if (f == 0) { // the thumb leaves near the wrist, pointing forward
            base = wrist + dir * (0.15 * h) + Vec3(0, -0.01, lateral[0]);
            along = (dir + Vec3(0, 0, 1)).normalized();
        }
        int parent = hand;
        Vec3 at = base;
        for (int k = 0; k < spec.phalanges; ++k) {
            parent = b.add({ZooRole::Finger, side, f, k}, parent, at);
            at += along * phalanx[k];
        }
        if (spec.endSites)
            addEnd(b, ZooRole::FingerEnd, side, f, parent, at);
    }
}

void addArm(Builder &b, int chest, const Vec3 &chestAt, Side side, Truth &truth)
{
    const ZooSpec &spec = b.spec();
    const double s = side == Side::Left ? 1 : -1;
    const Vec3 dir = spec.aPose ? Vec3(s * std::sqrt(0.5), -std::sqrt(0.5), 0) : Vec3(s, 0, 0);
    int parent = chest;
    Vec3 shoulder = chestAt + Vec3(s * 0.18, -0.05, 0);
    if (spec.clavicles) {
        const Vec3 start = chestAt + Vec3(s * 0.03, -0.02, 0);
        parent = b.add({ZooRole::Clavicle, side}, chest, start);
        shoulder = start + Vec3(s * b.len(Clavicle), -0.03, 0);
    }
    const Vec3 elbow = shoulder + dir * b.len(UpperArm);
    const Vec3 wrist = elbow + dir * b.len(ForeArm);
    const int upper = b.add({ZooRole::UpperArm, side}, parent, shoulder);
    if (spec.twistLeaves)
        b.add({ZooRole::UpperArmTwist, side}, upper, shoulder + 0.5 * (elbow - shoulder));
    const int fore = b.add({ZooRole::ForeArm, side}, upper, elbow);
    if (spec.twistLeaves)
        b.add({ZooRole::ForeArmTwist, side}, fore, elbow + 0.7 * (wrist - elbow));
    const int hand = b.add({ZooRole::Hand, side}, fore, wrist);
    if (spec.fingers == 0)
        addEnd(b, ZooRole::HandEnd, side, 0, hand, wrist + dir * b.len(Hand)); // a BVH's End Site
    else
        addFingers(b, hand, wrist, dir, side);
    truth.extremities[static_cast<int>(side == Side::Left ? Extremity::LeftHand : Extremity::RightHand)] =
        hand;
}

void addFace(Builder &b, int head, const Vec3 &at)
{
    const double k = b.len(Head) / kBase[Head];
    const int face = b.spec().faceRoot ? b.add({ZooRole::FaceRoot}, head, at) : head;
    const int jaw = b.add({ZooRole::Jaw}, face, at + k * Vec3(0, -0.02, 0.04));
    b.add({ZooRole::Chin}, jaw, at + k * Vec3(0, -0.06, 0.1));
    for (Side side : {Side::Left, Side::Right}) {
        const double s = side == Side::Left ? 1 : -1;
        b.add({ZooRole::Eye, side}, face, at + k * Vec3(s * 0.032, 0.085, 0.085));
        b.add({ZooRole::Brow, side}, face, at + k * Vec3(s * 0.03, 0.11, 0.095));
    }
    b.add({ZooRole::Nose}, face, at + k * Vec3(0, 0.06, 0.105));
}

/** Hair or a skirt: secondaries hanging behind the head (VRoid's J_Sec_). */
void addSecondaries(Builder &b, int head, const Vec3 &at)
{
    for (int i = 0; i < 2; ++i) {
        const double x = i == 0 ? 0.04 : -0.04;
        const int a = b.add({ZooRole::Secondary, Side::None, i, 0}, head, at + Vec3(x, 0.15, -0.08));
        b.add({ZooRole::Secondary, Side::None, i, 1}, a, at + Vec3(x, 0.02, -0.11));
    }
}

Truth build(Builder &b)
{
    const ZooSpec &spec = b.spec();
    Truth truth;
    const Vec3 hips(0, b.len(Ankle) + b.len(Calf) + b.len(Thigh) + 0.04, 0);
    int top = -1;
    if (b.names().hasFloorRoot())
        top = b.add({ZooRole::FloorRoot}, -1, Vec3::Zero());
    if (b.names().hasHipsParent())
        top = b.add({ZooRole::HipsParent}, top, hips);
    const int pelvis = b.add({ZooRole::Hips}, top, hips);
    truth.root = pelvis;
    int legs = pelvis;
    if (b.names().hasLegCarrier())
        legs = b.add({ZooRole::LegCarrier}, pelvis, hips);
    for (Side side : {Side::Left, Side::Right})
        addLeg(b, legs, hips, side, truth);
    int chest = pelvis;
    Vec3 at = hips;
    const double spineStep = (b.len(Spine) - 0.05) / spec.spineBones;
    for (int i = 0; i < spec.spineBones; ++i) {
        at += Vec3(0, spineStep, i % 2 ? 0.004 : -0.004);
        chest = b.add({ZooRole::Spine, Side::None, i, spec.spineBones}, chest, at);
    }
    const Vec3 chestAt = at;
    for (Side side : {Side::Left, Side::Right})
        addArm(b, chest, chestAt, side, truth);
    int neck = chest;
    at += Vec3(0, 0.05, 0);
    for (int i = 0; i < spec.neckBones; ++i) {
        neck = b.add({ZooRole::Neck, Side::None, i, spec.spineBones}, neck, at);
        at += Vec3(0, b.len(Neck) / spec.neckBones, 0.005);
    }
    const int head = b.add({ZooRole::HeadJoint, Side::None, spec.spineBones + spec.neckBones}, neck, at);
    truth.extremities[static_cast<int>(Extremity::Head)] = head;
    if (spec.faceBones)
        addFace(b, head, at);
    if (!spec.faceBones || spec.endSites)
        addEnd(b, ZooRole::HeadEnd, Side::None, spec.spineBones + spec.neckBones, head,
               at + Vec3(0, b.len(Head), 0));
    if (spec.naming == ZooNaming::Vroid)
        addSecondaries(b, head, at);
    if (spec.naming == ZooNaming::RigifyGenerated) {
        // Controls and mechanism bones beside the deform chain, as Rigify generates them.
        const auto &e = truth.extremities;
        for (const auto &[name, at] : std::vector<std::pair<std::string, int>>{{"torso", pelvis},
                                                                               {"hips", pelvis},
                                                                               {"chest", chest},
                                                                               {"neck", neck},
                                                                               {"head", head},
                                                                               {"hand_ik.L", e[1]},
                                                                               {"hand_fk.L", e[1]},
                                                                               {"hand_ik.R", e[2]},
                                                                               {"foot_ik.L", e[3]},
                                                                               {"foot_fk.L", e[3]},
                                                                               {"foot_ik.R", e[4]},
                                                                               {"MCH-foot.L", e[3]},
                                                                               {"MCH-head", head}})
            b.addNamed(name, top, at);
    }
    return truth;
}

} // namespace

const char *zooNamingId(ZooNaming naming)
{
    return ZooNames::id(naming);
}

ZooSpec zooSpec(unsigned seed)
{
    std::mt19937 rng(seed);
    ZooSpec spec;
    spec.seed = seed;
    spec.naming = static_cast<ZooNaming>(pick(rng, kZooNamingCount));
    spec.spineBones = 2 + pick(rng, 6);
    spec.neckBones = 1 + pick(rng, 3);
    spec.faceBones = pick(rng, 2) == 1;
    spec.faceRoot = spec.faceBones && pick(rng, 2) == 1;
    spec.endSites = pick(rng, 2) == 1;
    spec.clavicles = pick(rng, 3) != 0;
    spec.twistLeaves = pick(rng, 2) == 1;
    spec.fingers = std::array<int, 3>{0, 3, 5}[pick(rng, 3)];
    spec.phalanges = 2 + pick(rng, 2);
    const int feet = pick(rng, 3); // toes, heel, both
    spec.toes = feet != 1;
    spec.heel = feet != 0;
    spec.aPose = pick(rng, 2) == 1;
    spec.scale = pick(rng, 2) == 1 ? 100.0 : 1.0;
    for (double &p : spec.proportions)
        p = uniform(rng, 0.8, 1.2);
    return spec;
}

ZooRig makeZooRig(const ZooSpec &spec, std::string name, bool heldOut)
{
    Builder builder(spec);
    const Truth truth = build(builder);
    ZooRig rig;
    rig.name = std::move(name);
    rig.spec = spec;
    rig.heldOut = heldOut;
    rig.character.spec = "zoo:" + rig.name;
    rig.character.metresPerUnit = 1.0 / spec.scale;
    rig.character.skeleton = std::move(builder.skeleton());
    builder.names().renumber(rig.character.skeleton);
    const Skeleton &s = rig.character.skeleton;
    rig.root = s.names[truth.root];
    for (int e = 0; e < kExtremityCount; ++e)
        rig.expected[e] = s.names[truth.extremities[e]];
    (void)finishCharacter(rig.character); // a zoo rig is a valid skeleton; whether it is found is the test
    return rig;
}

std::string zooRigName(const std::string &prefix, int index, const ZooSpec &spec)
{
    char number[8];
    std::snprintf(number, sizeof number, "%02d", index);
    std::string name = prefix + number + "_" + zooNamingId(spec.naming) + (spec.scale > 1 ? "_cm" : "_m");
    if (spec.twistLeaves)
        name += "_twist";
    if (spec.faceBones)
        name += "_face";
    if (spec.aPose)
        name += "_apose";
    name += "_f" + std::to_string(spec.fingers);
    return name;
}

ZooRig makeZooRig(unsigned seed)
{
    const ZooSpec spec = zooSpec(seed);
    return makeZooRig(spec, zooRigName("seed", static_cast<int>(seed), spec));
}

std::vector<ZooRig> makeRigZoo()
{
    std::vector<ZooRig> zoo;
    // Tuning: the continuous draws from the seed, the kinds spread over the twelve so each is there.
    for (int i = 0; i < 12; ++i) {
        ZooSpec spec = zooSpec(static_cast<unsigned>(i + 1));
        spec.naming = static_cast<ZooNaming>(i % kZooNamingCount);
        spec.spineBones = 2 + i % 6;
        spec.neckBones = 1 + i % 3;
        spec.faceBones = i % 2 == 1;
        spec.faceRoot = spec.faceBones && i % 4 == 1;
        spec.endSites = i % 4 != 3;
        spec.clavicles = i % 5 != 2;
        spec.twistLeaves = i % 3 != 1;
        spec.fingers = std::array<int, 3>{5, 0, 3}[i % 3 == 0 ? 0 : (i % 3 == 1 ? 1 : 2)];
        spec.phalanges = 2 + i % 2;
        spec.toes = i % 4 != 2;
        spec.heel = i % 4 != 0;
        spec.aPose = i % 2 == 0;
        spec.scale = (i / 2) % 2 == 1 ? 100.0 : 1.0;
        zoo.push_back(makeZooRig(spec, zooRigName("zoo", i + 1, spec)));
    }
    // Held out: everything drawn from the seed.
    for (int i = 0; i < 8; ++i) {
        const ZooSpec spec = zooSpec(1001u + static_cast<unsigned>(i));
        zoo.push_back(makeZooRig(spec, zooRigName("held", i + 1, spec), true));
    }
    return zoo;
}

} // namespace linea
