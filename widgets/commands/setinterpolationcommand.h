#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "project/project.h"

#include "commands/editcommand.h"

#include <vector>

namespace linea {

class Document;

/** Sets the interpolation of the segments starting at some keyframes; undo puts each one back. */
class SetInterpolationCommand : public EditCommand
{
public:
    SetInterpolationCommand(Document *document, std::vector<int> frames, Interpolation interpolation);

    void redo() override;
    void undo() override;
    int id() const override;

private:
    Document *mDocument;
    std::vector<int> mFrames;
    Interpolation mInterpolation;
    std::vector<Interpolation> mOld; ///< per frame, filled by redo
};

/** The interpolation's name as the user reads it (translated). */
QString interpolationName(Interpolation interpolation);
/** What the interpolation does to the segment, one translated sentence (menu tooltips). */
QString interpolationHint(Interpolation interpolation);

} // namespace linea
