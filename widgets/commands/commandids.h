#pragma once
// The ids of the undo commands (QUndoCommand::id), one enum so that mergeWith never mixes two kinds.

namespace linea {

enum class CommandId : int {
    AddStroke = 1,
    RemoveLastStroke,
    AddKeyframe,
    RemoveKeyframes,
    MoveKeyframes, ///< merges: one drag of keys is one undo step
    DuplicateKeyframe,
    SetInterpolation,
    SetSequenceLength, ///< merges consecutive changes (spin box steps)
    SetFps,            ///< merges consecutive changes (spin box steps)
    ChangeCharacter,
    SetReferenceImage,
    PinJoint,
    SetFloor,
    KeyframePose, ///< paste, mirror, breakdown: a whole pose on a key
    SetShotCamera,
};

constexpr int commandId(CommandId id)
{
    return static_cast<int>(id);
}

} // namespace linea
