#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "project/project.h"

#include "commands/editcommand.h"

#include <vector>

namespace linea {

class Document;

/** Removes one or more keyframes (all or none) and keeps them, strokes and poses, for undo. */
class RemoveKeyframesCommand : public EditCommand
{
public:
    RemoveKeyframesCommand(Document *document, std::vector<int> frames);

    void redo() override;
    void undo() override;
    int id() const override;

private:
    Document *mDocument;
    std::vector<int> mFrames;        ///< sorted, unique
    std::vector<Keyframe> mRemoved; ///< what redo took out, in frame order
};

} // namespace linea
