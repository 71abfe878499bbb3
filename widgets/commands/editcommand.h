#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include <QUndoCommand>

#include <utility>

namespace linea {

/**
 * A command whose first redo() may be refused by core. Document::pushEdit runs that first redo
 * itself and only pushes the command when it was not refused: QUndoStack::push would otherwise
 * drop the redo history even for a refused (obsolete) command. The redo() push then calls is
 * skipped through alreadyApplied().
 */
class EditCommand : public QUndoCommand
{
public:
    using QUndoCommand::QUndoCommand;

    void markApplied() { mApplied = true; }

protected:
    /** True once, for the redo() QUndoStack::push calls on a command pushEdit already applied. */
    bool alreadyApplied() { return std::exchange(mApplied, false); }

private:
    bool mApplied = false;
};

} // namespace linea
