#include "changecharactercommand.h"

#include "coremessages.h"
#include "document.h"

#include "anim/strokeops.h"

#include <QCoreApplication>

namespace linea {

std::unique_ptr<ChangeCharacterCommand> ChangeCharacterCommand::create(Document *document, Character character,
                                                                       HumanoidOverride humanoidOverride,
                                                                       QString *error)
{
    Project changed = document->project();
    const std::string spec = character.spec;
    if (Status solved = changeCharacter(changed, character, spec); !solved) {
        if (error)
            *error = coreMessage(solved.message());
        return nullptr;
    }
    State after;
    after.character = std::make_unique<Character>(std::move(character));
    after.spec = spec;
    after.humanoid = std::move(humanoidOverride);
    after.keyframes = std::move(changed.keyframes);
    return std::unique_ptr<ChangeCharacterCommand>(new ChangeCharacterCommand(document, std::move(after)));
}

ChangeCharacterCommand::ChangeCharacterCommand(Document *document, State other)
    : mDocument(document), mOther(std::move(other))
{
    setText(QCoreApplication::translate("ChangeCharacterCommand", "Change Character"));
}

void ChangeCharacterCommand::swapWithDocument()
{
    // The project is edited first so that views hear characterChanged with a consistent document.
    Project &project = mDocument->projectForEdit();
    std::swap(project.character, mOther.spec);
    std::swap(project.humanoid, mOther.humanoid);
    std::swap(project.keyframes, mOther.keyframes);
    mOther.character = mDocument->exchangeCharacter(std::move(mOther.character));
}

void ChangeCharacterCommand::redo()
{
    swapWithDocument();
}

void ChangeCharacterCommand::undo()
{
    swapWithDocument();
}

} // namespace linea
