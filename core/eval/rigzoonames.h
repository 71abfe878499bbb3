#pragma once
// eval/: the joint names of the rig zoo's naming schemes (rigzoo.cpp builds the joints).

#include "eval/rigzoo.h"

#include <string>

namespace linea {

enum class ZooSide { None, Left, Right };

/** What a zoo joint is, whatever the scheme calls it. */
enum class ZooRole {
    FloorRoot,
    HipsParent,
    Hips,
    LegCarrier,
    Thigh,
    ThighTwist,
    Calf,
    CalfTwist,
    Foot,
    Toe,
    ToeEnd,
    Heel,
    Spine,
    Neck,
    HeadJoint,
    HeadEnd,
    FaceRoot,
    Jaw,
    Chin,
    Eye,
    Brow,
    Nose,
    Secondary,
    Clavicle,
    UpperArm,
    UpperArmTwist,
    ForeArm,
    ForeArmTwist,
    Hand,
    HandEnd,
    Finger,
    FingerEnd,
};

/**
 * One joint's role. `index`: the spine or neck bone (from the pelvis up), the finger (0 thumb ...
 * 4 pinky), the secondary chain, or for the head the number of spine and neck bones below it;
 * `sub`: the phalanx, the link of a secondary, or for a spine or neck bone the spine's length.
 */
struct ZooJointRole {
    ZooRole role;
    ZooSide side = ZooSide::None;
    int index = 0;
    int sub = 0;
};

/** A scheme's names and the joints it adds around the body (a root on the floor, Daz's pelvis). */
class ZooNames
{
public:
    explicit ZooNames(ZooNaming naming) : mNaming(naming) {}

    static const char *id(ZooNaming naming);
    std::string name(const ZooJointRole &role) const;
    bool hasFloorRoot() const;      ///< Unreal's root, CC's BoneRoot, VRoid's Root, Rigify's root
    bool hasHipsParent() const;     ///< Biped's "Bip01" on its pelvis
    bool hasLegCarrier() const;     ///< a joint on the hips carrying both legs (CC, Daz)
    bool legCarrierPerSide() const; ///< one per leg (MakeHuman's pelvis.L)
    /** Numbered schemes name every joint by its index once it is built. */
    void renumber(Skeleton &skeleton) const;

private:
    ZooNaming mNaming;
};

} // namespace linea
