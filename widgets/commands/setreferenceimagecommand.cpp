#include "setreferenceimagecommand.h"

#include "coremessages.h"
#include "document.h"

#include "project/projectio.h"

#include <QCoreApplication>

#include <algorithm>

namespace linea {

SetReferenceImageCommand::SetReferenceImageCommand(Document *document, ReferenceImage image)
    : mDocument(document), mScope(image.frame), mImage(std::move(image))
{
    setText(QCoreApplication::translate("SetReferenceImageCommand", "Set Reference Image"));
}

SetReferenceImageCommand::SetReferenceImageCommand(Document *document, std::optional<int> frame)
    : mDocument(document), mScope(frame)
{
    setText(QCoreApplication::translate("SetReferenceImageCommand", "Remove Reference Image"));
}

SetReferenceImageCommand *SetReferenceImageCommand::clear(Document *document, std::optional<int> frame)
{
    return new SetReferenceImageCommand(document, frame);
}

void SetReferenceImageCommand::put(const std::vector<ReferenceImage> &images)
{
    mDocument->projectForEdit().referenceImages = images;
    mDocument->projectEdited();
}

void SetReferenceImageCommand::redo()
{
    Project &project = mDocument->projectForEdit();
    mBefore = project.referenceImages;
    std::vector<ReferenceImage> after = mBefore;
    std::erase_if(after, [&](const ReferenceImage &r) { return r.frame == mScope; });
    if (mImage)
        after.push_back(*mImage);
    // Checked like a loaded file would be, so a saved project always reads back.
    Project check;
    check.length = project.length;
    check.referenceImages = after;
    if (Status valid = validateProject(check); !valid || after == mBefore) {
        if (!valid)
            mDocument->refuse(coreMessage(valid.message()));
        setObsolete(true);
        return;
    }
    put(after);
}

void SetReferenceImageCommand::undo()
{
    put(mBefore);
}

} // namespace linea
