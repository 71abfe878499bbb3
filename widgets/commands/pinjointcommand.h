#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "project/project.h"

#include "commands/editcommand.h"

#include <optional>

namespace linea {

class Document;

/**
 * Pins a joint at a world position on a frame's keyframe (adding the keyframe, at the pose the
 * sequence has there, when the frame has none), or unpins it. The next strokes drawn on the key
 * hold it (Stroke::pins). Undo puts the keyframe back as it was.
 */
class PinJointCommand : public EditCommand
{
public:
    /** Pins pin.joint at pin.position on the keyframe at key.frame, adding `key` when there is none. */
    static PinJointCommand *pin(Document *document, Keyframe key, JointPin pin);
    static PinJointCommand *unpin(Document *document, int frame, std::string joint);

    void redo() override;
    void undo() override;
    int id() const override;

private:
    PinJointCommand(Document *document, int frame, JointPin pin, bool pinning);

    Document *mDocument;
    int mFrame;
    JointPin mPin;
    bool mPinning;
    Keyframe mNewKey;                ///< the keyframe a pin adds when the frame has none
    std::optional<Keyframe> mBefore; ///< nullopt: the frame had no keyframe
    std::optional<Keyframe> mAfter;  ///< set by the first redo
};

} // namespace linea
