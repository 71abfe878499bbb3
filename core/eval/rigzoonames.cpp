// The rig zoo's names: how each convention spells a body part, a side, a chain's number and an end.
#include "eval/rigzoonames.h"

#include <cstdio>

namespace linea {

namespace {

using R = ZooRole;
using N = ZooNaming;

/** How each scheme spells one role (a generated Rigify rig spells it as the metarig does). */
struct NameRow {
    R role;
    const char *mixamo, *rigify, *unreal, *biped, *cc, *vroid, *daz, *makehuman;

    const char *spelling(N naming) const
    {
        switch (naming) {
        case N::RigifyMetarig:
        case N::RigifyGenerated:
            return rigify;
        case N::Unreal:
            return unreal;
        case N::Biped:
            return biped;
        case N::CharacterCreator:
            return cc;
        case N::Vroid:
            return vroid;
        case N::Daz:
            return daz;
        case N::MakeHuman:
            return makehuman;
        default:
            return mixamo;
        }
    }
};

std::string number(int value, const char *format)
{
    char text[16];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

/** The finger's word in the scheme: thumb, index, middle, ring, pinky. */
std::string fingerWord(N naming, int finger)
{
    static const char *mixamo[5] = {"Thumb", "Index", "Middle", "Ring", "Pinky"};
    static const char *rigify[5] = {"thumb", "f_index", "f_middle", "f_ring", "f_pinky"};
    static const char *lower[5] = {"thumb", "index", "middle", "ring", "pinky"};
    static const char *cc[5] = {"Thumb", "Index", "Mid", "Ring", "Pinky"};
    static const char *vroid[5] = {"Thumb", "Index", "Middle", "Ring", "Little"};
    switch (naming) {
    case N::RigifyMetarig:
    case N::RigifyGenerated:
        return rigify[finger];
    case N::Unreal:
        return lower[finger];
    case N::CharacterCreator:
    case N::Daz:
        return cc[finger];
    case N::Vroid:
        return vroid[finger];
    default:
        return mixamo[finger];
    }
}

/** The unsided word of a limb role, or nullptr when the role is not a limb's. */
const char *limbWord(N naming, R role)
{
    static const NameRow rows[] = {
        {R::Clavicle, "Shoulder", "shoulder", "clavicle", "Clavicle", "Clavicle", "Shoulder", "Collar",
         "clavicle"},
        {R::UpperArm, "Arm", "upper_arm", "upperarm", "UpperArm", "Upperarm", "UpperArm", "ShldrBend",
         "upperarm01"},
        {R::UpperArmTwist, "ArmTwist", "upper_arm_twist", "upperarm_twist_01", "UpArmTwist",
         "UpperarmTwist01", "UpperArmTwist", "ShldrTwist", "upperarm_twist"},
        {R::ForeArm, "ForeArm", "forearm", "lowerarm", "Forearm", "Forearm", "LowerArm", "ForearmBend",
         "lowerarm01"},
        {R::ForeArmTwist, "ForeArmTwist", "forearm_twist", "lowerarm_twist_01", "ForeTwist", "ForearmTwist01",
         "LowerArmTwist", "ForearmTwist", "lowerarm_twist"},
        {R::Hand, "Hand", "hand", "hand", "Hand", "Hand", "Hand", "Hand", "wrist"},
        {R::Thigh, "UpLeg", "thigh", "thigh", "Thigh", "Thigh", "UpperLeg", "ThighBend", "upperleg01"},
        {R::ThighTwist, "UpLegTwist", "thigh_twist", "thigh_twist_01", "ThighTwist", "ThighTwist01",
         "UpperLegTwist", "ThighTwist", "upperleg_twist"},
        {R::Calf, "Leg", "shin", "calf", "Calf", "Calf", "LowerLeg", "Shin", "lowerleg01"},
        {R::CalfTwist, "LegTwist", "shin_twist", "calf_twist_01", "CalfTwist", "CalfTwist01", "LowerLegTwist",
         "ShinTwist", "lowerleg_twist"},
        {R::Foot, "Foot", "foot", "foot", "Foot", "Foot", "Foot", "Foot", "foot"},
        {R::Toe, "ToeBase", "toe", "ball", "Toe0", "ToeBase", "ToeBase", "Toe", "toe1-1"},
        {R::Heel, "Heel", "heel.02", "heel", "Heel", "Heel", "Heel", "Heel", "heel"},
        {R::Eye, "Eye", "eye", "eye", "Eye", "Eye", "FaceEye", "Eye", "eye"},
        {R::Brow, "Brow", "brow.T", "brow", "Brow", "Brow", "FaceBrow", "Brow", "brow"},
        {R::LegCarrier, "", "", "", "", "", "", "", "pelvis"},
    };
    for (const NameRow &row : rows)
        if (row.role == role)
            return row.spelling(naming);
    return nullptr;
}

/** A sided name as the scheme writes it: "mixamorig:LeftHand", "hand.L", "hand_l", "Bip01 L Hand". */
std::string sided(N naming, const std::string &word, ZooSide side, bool adjuster = false)
{
    const bool left = side == ZooSide::Left;
    switch (naming) {
    case N::RigifyMetarig:
    case N::MakeHuman:
        return word + (left ? ".L" : ".R");
    case N::RigifyGenerated:
        return "DEF-" + word + (left ? ".L" : ".R");
    case N::Unreal:
        return word + (left ? "_l" : "_r");
    case N::Biped:
        return std::string("Bip01 ") + (left ? "L " : "R ") + word;
    case N::CharacterCreator:
        return std::string("CC_Base_") + (left ? "L_" : "R_") + word;
    case N::Vroid:
        return std::string(adjuster ? "J_Adj_" : "J_Bip_") + (left ? "L_" : "R_") + word;
    case N::Daz:
        return std::string(left ? "l" : "r") + word;
    default:
        return std::string("mixamorig:") + (left ? "Left" : "Right") + word;
    }
}

/** The End Site after a joint: Blender's "_end", Biped's "Nub", Mixamo's "_End". */
std::string endOf(N naming, const std::string &joint)
{
    switch (naming) {
    case N::Biped:
        return joint + "Nub";
    case N::Mixamo:
    case N::Numbered:
    case N::BareNumbers:
        return joint + "_End";
    default:
        return joint + "_end";
    }
}

std::string fingerName(N naming, const ZooJointRole &r)
{
    const std::string w = fingerWord(naming, r.index);
    switch (naming) {
    case N::RigifyMetarig:
    case N::RigifyGenerated:
        return sided(naming, w + number(r.sub + 1, ".%02d"), r.side);
    case N::Unreal:
        return sided(naming, w + number(r.sub + 1, "_%02d"), r.side);
    case N::Biped:
        return sided(naming, "Finger" + std::to_string(r.index) + (r.sub > 0 ? std::to_string(r.sub) : ""),
                     r.side);
    case N::MakeHuman:
        return sided(naming, "finger" + std::to_string(r.index + 1) + "-" + std::to_string(r.sub + 1),
                     r.side);
    case N::CharacterCreator:
    case N::Vroid:
    case N::Daz:
        return sided(naming, w + std::to_string(r.sub + 1), r.side);
    default:
        return sided(naming, "Hand" + w + std::to_string(r.sub + 1), r.side);
    }
}

/** Spine and neck bones, from the pelvis up, and the head (index: the bones below it). */
std::string columnName(N naming, const ZooJointRole &r)
{
    const bool neck = r.role == R::Neck, head = r.role == R::HeadJoint;
    const int i = r.index;
    switch (naming) {
    case N::RigifyMetarig:
    case N::RigifyGenerated: {
        const int n = head ? i + 1 : (neck ? r.sub + i + 1 : i + 1);
        return (naming == N::RigifyGenerated ? "DEF-spine" : "spine") + number(n, ".%03d");
    }
    case N::Unreal:
        return head ? "head" : (neck ? "neck_" : "spine_") + number(i + 1, "%02d");
    case N::Biped:
        return head ? "Bip01 Head" : (neck ? "Bip01 Neck" : "Bip01 Spine") + (i > 0 ? std::to_string(i) : "");
    case N::CharacterCreator:
        if (head)
            return "CC_Base_Head";
        if (neck)
            return "CC_Base_NeckTwist" + number(i + 1, "%02d");
        return i == 0 ? "CC_Base_Waist" : "CC_Base_Spine" + number(i, "%02d");
    case N::Vroid: {
        static const char *spine[3] = {"Spine", "Chest", "UpperChest"};
        if (head)
            return "J_Bip_C_Head";
        if (neck)
            return "J_Bip_C_Neck" + (i > 0 ? std::to_string(i + 1) : "");
        return std::string("J_Bip_C_") + (i < 3 ? spine[i] : "Spine" + std::to_string(i + 1));
    }
    case N::Daz: {
        static const char *spine[4] = {"abdomenLower", "abdomenUpper", "chestLower", "chestUpper"};
        static const char *necks[3] = {"neckLower", "neckUpper", "neckTop"};
        if (head)
            return "head";
        if (neck)
            return necks[i];
        return i < 4 ? spine[i] : "chestUpper" + std::to_string(i - 2);
    }
    case N::MakeHuman:
        return head ? "head" : (neck ? "neck" : "spine") + number(neck ? i + 1 : r.sub - i, "%02d");
    default:
        return head
                   ? "mixamorig:Head"
                   : std::string("mixamorig:") + (neck ? "Neck" : "Spine") + (i > 0 ? std::to_string(i) : "");
    }
}

/** The joints that are not limbs or the column: hips, roots, the face. */
std::string centreName(N naming, const ZooJointRole &r)
{
    static const NameRow rows[] = {
        {R::FloorRoot, "Root", "root", "root", "", "CC_Base_BoneRoot", "Root", "", ""},
        {R::HipsParent, "", "", "", "Bip01", "", "", "", ""},
        {R::Hips, "mixamorig:Hips", "spine", "pelvis", "Bip01 Pelvis", "CC_Base_Hip", "J_Bip_C_Hips", "hip",
         "root"},
        {R::LegCarrier, "", "", "", "", "CC_Base_Pelvis", "", "pelvis", ""},
        {R::FaceRoot, "mixamorig:Face", "face", "FACIAL_C_FacialRoot", "Bip01 Face", "CC_Base_FacialBone",
         "J_Adj_C_Face", "upperFaceRig", "face"},
        {R::Jaw, "mixamorig:Jaw", "jaw", "FACIAL_C_Jaw", "Bip01 Jaw", "CC_Base_JawRoot", "J_Adj_C_FaceJaw",
         "lowerJaw", "jaw"},
        {R::Chin, "mixamorig:Chin", "chin", "FACIAL_C_Chin", "Bip01 Chin", "CC_Base_Chin", "J_Adj_C_FaceChin",
         "Chin", "chin"},
        {R::Nose, "mixamorig:Nose", "nose", "FACIAL_C_Nose", "Bip01 Nose", "CC_Base_Nose", "J_Adj_C_FaceNose",
         "Nose", "nose"},
    };
    for (const NameRow &row : rows) {
        if (row.role != r.role)
            continue;
        if (naming == N::RigifyGenerated)
            return r.role == R::FloorRoot ? std::string("root") : "DEF-" + std::string(row.rigify);
        return row.spelling(naming);
    }
    return "joint";
}

} // namespace

const char *ZooNames::id(ZooNaming naming)
{
    static const char *ids[kZooNamingCount] = {"numbered",   "numbers", "mixamo",   "rigify",
                                               "rigify_def", "unreal",  "biped",    "cc",
                                               "vroid",      "daz",     "makehuman"};
    return ids[static_cast<int>(naming)];
}

std::string ZooNames::name(const ZooJointRole &r) const
{
    switch (r.role) {
    case R::Spine:
    case R::Neck:
    case R::HeadJoint:
        return columnName(mNaming, r);
    case R::HeadEnd:
        return endOf(mNaming, columnName(mNaming, {R::HeadJoint, ZooSide::None, r.index}));
    case R::Finger:
        return fingerName(mNaming, r);
    case R::FingerEnd:
        return endOf(mNaming, fingerName(mNaming, {R::Finger, r.side, r.index, 2}));
    case R::HandEnd:
        return endOf(mNaming, name({R::Hand, r.side}));
    case R::ToeEnd:
        return endOf(mNaming, name({R::Toe, r.side}));
    case R::Secondary:
        return "J_Sec_Hair" + std::to_string(r.index + 1) + number(r.sub + 1, "_%02d");
    case R::LegCarrier:
        if (r.side != ZooSide::None)
            return sided(mNaming, limbWord(mNaming, r.role), r.side);
        return centreName(mNaming, r);
    default:
        break;
    }
    if (r.side != ZooSide::None) {
        const bool adjuster =
            mNaming == N::Vroid &&
            (r.role == R::Eye || r.role == R::Brow || r.role == R::UpperArmTwist ||
             r.role == R::ForeArmTwist || r.role == R::ThighTwist || r.role == R::CalfTwist);
        return sided(mNaming, limbWord(mNaming, r.role), r.side, adjuster);
    }
    return centreName(mNaming, r);
}

bool ZooNames::hasFloorRoot() const
{
    return mNaming == N::Unreal || mNaming == N::CharacterCreator || mNaming == N::Vroid ||
           mNaming == N::RigifyGenerated;
}

bool ZooNames::hasHipsParent() const
{
    return mNaming == N::Biped;
}

bool ZooNames::hasLegCarrier() const
{
    return mNaming == N::CharacterCreator || mNaming == N::Daz;
}

bool ZooNames::legCarrierPerSide() const
{
    return mNaming == N::MakeHuman;
}

void ZooNames::renumber(Skeleton &skeleton) const
{
    if (mNaming != N::Numbered && mNaming != N::BareNumbers)
        return;
    for (int j = 0; j < skeleton.size(); ++j)
        skeleton.names[j] = (mNaming == N::Numbered ? "j" : "") + std::to_string(j);
}

} // namespace linea
