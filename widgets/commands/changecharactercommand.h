#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "character/character.h"
#include "math/worldmapping.h"
#include "project/project.h"

#include <QString>
#include <QUndoCommand>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace linea {

class Document;

/**
 * Puts another character under the project: its spec, humanoid override and placement, and every keyframe
 * re-solved with the same strokes, or carried over unsolved when it is the same skeleton again
 * (anim/characterchange.h), and the shot camera as the change left it. The work runs once, in
 * create(); redo and undo then swap the two states, so undo restores the previous character,
 * override, keyframes and shot camera exactly. A carried over change hands the document its
 * mapping of world space (the inverse on undo), so the views keep what they show.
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
        std::optional<CharacterPlacement> placement;
        std::vector<Keyframe> keyframes;
        std::optional<ShotCamera> shotCamera; ///< mapped or fitted with the character (characterchange.h)
    };

    ChangeCharacterCommand(Document *document, State other, std::optional<WorldMapping> mapping);
    /** Exchanges mOther with the document's state (redo and undo are the same swap). */
    void swapWithDocument(std::optional<WorldMapping> mapping);

    Document *mDocument;
    State mOther;                         ///< the state that is not in the document now
    std::optional<WorldMapping> mMapping; ///< old world -> new world when the skeleton is the same
};

} // namespace linea
