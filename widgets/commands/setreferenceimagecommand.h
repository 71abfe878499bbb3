#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "project/project.h"

#include <QUndoCommand>

#include <optional>
#include <vector>

namespace linea {

class Document;

/**
 * Sets the reference image of one scope (image.frame: that frame only; none: the whole
 * sequence), replacing the scope's previous image, or removes it (clear()). Undo restores the
 * project's images exactly.
 */
class SetReferenceImageCommand : public QUndoCommand
{
public:
    SetReferenceImageCommand(Document *document, ReferenceImage image);
    /** Removes the image of a scope. */
    static SetReferenceImageCommand *clear(Document *document, std::optional<int> frame);

    void redo() override;
    void undo() override;

private:
    SetReferenceImageCommand(Document *document, std::optional<int> frame);
    void put(const std::vector<ReferenceImage> &images);

    Document *mDocument;
    std::optional<int> mScope;
    std::optional<ReferenceImage> mImage; ///< nullopt: remove the scope's image
    std::vector<ReferenceImage> mBefore;
};

} // namespace linea
