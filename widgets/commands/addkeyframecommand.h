#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "project/project.h"

#include "commands/editcommand.h"

namespace linea {

class Document;

/** Inserts a keyframe (anim/keyframeops.h's addKeyframe); undo removes it again. */
class AddKeyframeCommand : public EditCommand
{
public:
    AddKeyframeCommand(Document *document, Keyframe keyframe);

    void redo() override;
    void undo() override;
    int id() const override;

private:
    Document *mDocument;
    Keyframe mKeyframe;
};

} // namespace linea
