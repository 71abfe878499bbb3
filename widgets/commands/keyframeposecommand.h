#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "project/project.h"
#include "util/expected.h"

#include "commands/editcommand.h"

#include <functional>
#include <optional>

namespace linea {

class Document;

/**
 * Puts a whole pose on a frame's keyframe (Paste Pose, Paste Mirrored, Mirror Pose, Insert
 * Breakdown), or marks it a breakdown (Mark as Breakdown): the first redo runs core's edit (anim/poseops.h, anim/breakdown.h), which adds the
 * key when the frame has none and keeps the key's old strokes as replaced history; undo puts the
 * keyframe back as it was (or removes the one added), redo as the edit left it, neither solving.
 */
class KeyframePoseCommand : public EditCommand
{
public:
    /** `edit` changes the project and returns the key's index, or core's refusal. */
    using Edit = std::function<Expected<int>(Project &)>;

    KeyframePoseCommand(Document *document, int frame, Edit edit, const QString &text);

    void redo() override;
    void undo() override;
    int id() const override;

    /** After the first redo: whether the frame had no keyframe before (the edit added one). */
    bool addedKeyframe() const { return !mBefore; }

private:
    Document *mDocument;
    int mFrame;
    Edit mEdit;
    std::optional<Keyframe> mBefore; ///< nullopt: the frame had no keyframe
    std::optional<Keyframe> mAfter;  ///< set by the first redo
};

} // namespace linea
