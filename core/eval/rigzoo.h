#pragma once
// eval/: a zoo of generated humanoid rigs (issue 26) with their extremities known, for the tests
// and the bench: the naming schemes users bring, and rigs whose joints have no names.

#include "character/character.h"

#include <array>
#include <string>
#include <vector>

namespace linea {

/** How a zoo rig names its joints. */
enum class ZooNaming {
    Numbered,         ///< "j0", "j1", ... in joint order
    BareNumbers,      ///< "0", "1", ...
    Mixamo,           ///< "mixamorig:LeftHand"
    RigifyMetarig,    ///< "spine" ... "spine.006", "hand.L", a "face" under the head
    RigifyGenerated,  ///< "DEF-hand.L" under a "root", with "head", "hips", "hand_ik.L" controls
    Unreal,           ///< "pelvis" under a "root" on the floor, "hand_l", "upperarm_twist_01_l"
    Biped,            ///< "Bip01 L Hand", "Bip01 HeadNub"
    CharacterCreator, ///< "CC_Base_L_Hand", the legs under "CC_Base_Pelvis" beside the waist
    Vroid,            ///< "J_Bip_L_Hand", "J_Sec_Hair1_01" secondaries, "J_Adj_L_FaceEye"
    Daz,              ///< "lHand", "lShldrBend", the legs under "pelvis" beside "abdomenLower"
    MakeHuman,        ///< "root", "wrist.L", "upperleg01.L" under "pelvis.L"
};
constexpr int kZooNamingCount = 11;

/** "numbered", "rigify_def", ...: the scheme's word in a zoo rig's name. */
const char *zooNamingId(ZooNaming naming);

/** What a zoo rig is made of; drawn from a seed by zooSpec(). */
struct ZooSpec {
    unsigned seed = 0;
    ZooNaming naming = ZooNaming::Numbered;
    int spineBones = 3;     ///< 2..7 between the pelvis and the neck
    int neckBones = 1;      ///< 1..3
    bool faceBones = false; ///< jaw, eyes, brows, nose under the head (else a head End Site)
    bool faceRoot = false;  ///< the face hangs from a joint on the head joint (Rigify's "face")
    bool endSites =
        true; ///< End Site leaves on the fingers and toes, and on the head (always without face bones)
    bool clavicles = true;
    bool twistLeaves = false; ///< one leaf along each upper arm, forearm, thigh and calf
    int fingers = 5;          ///< 0 (the hand carries an End Site), 3 or 5
    int phalanges = 3;        ///< 2 or 3 per finger
    bool toes = true;
    bool heel = false;                    ///< a heel leaf under the ankle; toes or heel or both
    bool aPose = false;                   ///< arms 45 degrees down, else a T
    double scale = 1;                     ///< 1: metres, 100: centimetres
    std::array<double, 12> proportions{}; ///< per segment, 0.8..1.2 (zooSpec draws them)
};

/** A generated humanoid with the joints its root and five extremities must be found at. */
struct ZooRig {
    std::string name; ///< "zoo03_unreal_cm_twist": index, scheme, units, what it has
    ZooSpec spec;
    bool heldOut = false; ///< not used for tuning: the rules are checked on it once
    Character character;
    std::string root;
    std::array<std::string, kExtremityCount> expected; ///< head, left hand, right hand, left foot, right foot
};

/** Everything about a rig drawn from `seed` (deterministic, the same on every platform). */
ZooSpec zooSpec(unsigned seed);

/** The rig a spec describes, Y up, facing +Z, its left on +X, finished by finishCharacter. */
ZooRig makeZooRig(const ZooSpec &spec, std::string name, bool heldOut = false);

/** makeZooRig(zooSpec(seed)), named "seed<seed>_...". */
ZooRig makeZooRig(unsigned seed);

/**
 * The zoo: 12 tuning rigs (seeds 1..12, their schemes, spine and neck lengths, fingers, heads and
 * poses spread so that every variety is there), then 8 held-out rigs drawn freely from seeds
 * 1001..1008 (heldOut set).
 */
std::vector<ZooRig> makeRigZoo();

} // namespace linea
