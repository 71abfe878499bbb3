#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "commands/editcommand.h"

namespace linea {

class Document;

/** Copies a keyframe (strokes, poses, interpolation) to a free frame; undo removes the copy. */
class DuplicateKeyframeCommand : public EditCommand
{
public:
    DuplicateKeyframeCommand(Document *document, int from, int to);

    void redo() override;
    void undo() override;
    int id() const override;

private:
    Document *mDocument;
    int mFrom;
    int mTo;
};

} // namespace linea
