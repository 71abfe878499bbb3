#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "commands/editcommand.h"

namespace linea {

class Document;

/**
 * Turns the floor limit of the solve on or off (Project::floor: off for a character on a ledge or
 * a rig that does not stand). Poses already solved stay as they are; the next strokes follow it.
 */
class SetFloorCommand : public EditCommand
{
public:
    SetFloorCommand(Document *document, bool floor);

    void redo() override;
    void undo() override;
    int id() const override;

private:
    void apply(bool floor);

    Document *mDocument;
    bool mFloor;
};

} // namespace linea
