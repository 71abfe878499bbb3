#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "commands/editcommand.h"

#include "project/project.h"

#include <optional>

namespace linea {

class Document;

/**
 * Sets the project's shot camera (Project::shotCamera), or clears it (nullopt). The view moving
 * to the shot camera is no edit and has no command; only what the project stores does.
 */
class SetShotCameraCommand : public EditCommand
{
public:
    SetShotCameraCommand(Document *document, std::optional<ShotCamera> shot);

    void redo() override;
    void undo() override;
    int id() const override;

private:
    void put(const std::optional<ShotCamera> &shot);

    Document *mDocument;
    std::optional<ShotCamera> mShot;
    std::optional<ShotCamera> mBefore;
};

} // namespace linea
