#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "commands/editcommand.h"

namespace linea {

class Document;

/** Changes the playback rate; keyframes keep their frames. Consecutive changes merge. */
class SetFpsCommand : public EditCommand
{
public:
    SetFpsCommand(Document *document, double fps);

    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    void apply(double fps);

    Document *mDocument;
    double mFps;
    double mOld = 0;
};

} // namespace linea
