#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "project/project.h"

#include "commands/editcommand.h"

#include <optional>

namespace linea {

class Document;

/**
 * Removes the last stroke of a frame's keyframe and replays the others (anim/strokeops.h). Keeps
 * that keyframe as it was before and after, so undo and redo restore it without solving again.
 */
class RemoveLastStrokeCommand : public EditCommand
{
public:
    RemoveLastStrokeCommand(Document *document, int frame);

    void redo() override;
    void undo() override;
    int id() const override;

private:
    void putKeyframe(const Keyframe &keyframe);

    Document *mDocument;
    int mFrame;
    std::optional<Keyframe> mBefore;
    std::optional<Keyframe> mAfter; ///< set by the first redo
};

} // namespace linea
