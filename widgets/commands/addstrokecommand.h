#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "project/project.h"

#include "commands/editcommand.h"

#include <optional>

namespace linea {

class Document;

/**
 * One stroke drawn on a frame: adds the keyframe if the frame has none, solves the stroke from
 * the keyframe's pose (anim/strokeops.h) and keeps the keyframe as it was before and after, so
 * undo and redo restore it exactly without solving again.
 */
class AddStrokeCommand : public EditCommand
{
public:
    AddStrokeCommand(Document *document, int frame, Stroke stroke);

    void redo() override;
    void undo() override;
    int id() const override;

private:
    Document *mDocument;
    int mFrame;
    Stroke mStroke;
    std::optional<Keyframe> mBefore; ///< nullopt: the frame had no keyframe
    std::optional<Keyframe> mAfter;  ///< set by the first redo
};

} // namespace linea
