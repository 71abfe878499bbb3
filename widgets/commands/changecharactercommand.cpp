#include "changecharactercommand.h"

#include "coremessages.h"
#include "document.h"

#include "anim/characterchange.h"

#include <QCoreApplication>

namespace linea {

std::unique_ptr<ChangeCharacterCommand> ChangeCharacterCommand::create(Document *document, Character character,
                                                                       HumanoidOverride humanoidOverride,
                                                                       QString *error)
{
    Project changed = document->project();
    const std::string spec = character.spec;
    const Expected<CharacterChange> change = changeCharacter(changed, document->character(), character, spec);
    if (!change) {
        if (error)
            *error = coreMessage(change.message());
        return nullptr;
    }
    State after;
    after.character = std::make_unique<Character>(std::move(character));
    after.spec = spec;
    after.humanoid = std::move(humanoidOverride);
    after.placement = changed.characterPlacement;
    after.keyframes = std::move(changed.keyframes);
    after.shotCamera = std::move(changed.shotCamera);
    return std::unique_ptr<ChangeCharacterCommand>(
        new ChangeCharacterCommand(document, std::move(after), change->sameSkeleton));
}

ChangeCharacterCommand::ChangeCharacterCommand(Document *document, State other,
                                               std::optional<WorldMapping> mapping)
    : mDocument(document), mOther(std::move(other)), mMapping(mapping)
{
    setText(QCoreApplication::translate("ChangeCharacterCommand", "Change Character"));
}

void ChangeCharacterCommand::swapWithDocument(std::optional<WorldMapping> mapping)
{
    // The project is edited first so that views hear characterChanged with a consistent document.
    Project &project = mDocument->projectForEdit();
    std::swap(project.character, mOther.spec);
    std::swap(project.humanoid, mOther.humanoid);
    std::swap(project.characterPlacement, mOther.placement);
    std::swap(project.keyframes, mOther.keyframes);
    const bool shotChanged = project.shotCamera || mOther.shotCamera; // moved with the character
    std::swap(project.shotCamera, mOther.shotCamera);
    mOther.character = mDocument->exchangeCharacter(std::move(mOther.character), mapping);
    if (shotChanged)
        emit mDocument->shotCameraChanged();
}

void ChangeCharacterCommand::redo()
{
    swapWithDocument(mMapping);
}

void ChangeCharacterCommand::undo()
{
    swapWithDocument(mMapping ? std::optional<WorldMapping>(mMapping->inverse()) : std::nullopt);
}

} // namespace linea
