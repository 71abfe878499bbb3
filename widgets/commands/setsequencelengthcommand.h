#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "commands/editcommand.h"

namespace linea {

class Document;

/**
 * Changes the sequence length (core refuses to cut off a keyframe). Consecutive changes merge,
 * so stepping a spin box from 48 to 60 is one undo step.
 */
class SetSequenceLengthCommand : public EditCommand
{
public:
    SetSequenceLengthCommand(Document *document, int length);

    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    void apply(int length);

    Document *mDocument;
    int mLength;
    int mOld = 0;
};

} // namespace linea
