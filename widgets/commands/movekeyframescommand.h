#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "util/expected.h"

#include "commands/editcommand.h"

#include <utility>
#include <vector>

namespace linea {

class Document;

/**
 * Retimes keyframes by the same number of frames, all or none (anim/keyframeops.h's
 * moveKeyframe, so core refuses taken or out-of-range frames). Commands of one drag (same
 * non-zero drag id) merge, as in Qt's undoframework MoveCommand: a drag is one undo step, and a
 * drag back to where it started leaves no step at all.
 */
class MoveKeyframesCommand : public EditCommand
{
public:
    MoveKeyframesCommand(Document *document, std::vector<int> frames, int delta, int dragId = 0);

    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    /** Moves the keyframes at frames by delta in an order where they never collide. */
    Status shift(const std::vector<int> &frames, int delta);
    std::vector<int> movedFrames() const;
    void updateText();

    Document *mDocument;
    std::vector<int> mFrames; ///< before the move, sorted, unique
    int mDelta;
    int mDragId;
};

} // namespace linea
