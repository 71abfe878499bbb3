#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "character/character.h"
#include "project/project.h"

#include <QString>
#include <QUndoCommand>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace linea {

class Document;

/**
 * Puts another character under the project: its spec and humanoid override, and every keyframe
 * re-solved with the same strokes (anim/strokeops.h changeCharacter). The solve runs once, in
 * create(); redo and undo then swap the two states, so undo restores the previous character,
 * override and keyframes exactly.
 */
class ChangeCharacterCommand : public QUndoCommand
{
public:
    using HumanoidOverride = std::map<std::string, std::string>;

    /**
     * Solves the document's keyframes for `character` (whose spec becomes the project's). Returns
     * nullptr and sets `error` when a stroke does not solve on the new rig; nothing changes then.
     */
    static std::unique_ptr<ChangeCharacterCommand> create(Document *document, Character character,
                                                          HumanoidOverride humanoidOverride, QString *error);

    void redo() override;
    void undo() override;

private:
    /** What the command changes: the character and the project fields that depend on it. */
    struct State {
        std::unique_ptr<Character> character;
        std::string spec;
        HumanoidOverride humanoid;
        std::vector<Keyframe> keyframes;
    };

    ChangeCharacterCommand(Document *document, State other);
    /** Exchanges mOther with the document's state (redo and undo are the same swap). */
    void swapWithDocument();

    Document *mDocument;
    State mOther; ///< the state that is not in the document now
};

} // namespace linea
