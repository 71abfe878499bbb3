#pragma once
// Undo commands over the Document, one class per file pair (Qt's undo framework).

#include "project/project.h"

#include <optional>

namespace linea {

class Document;

/**
 * Puts the keyframe at `frame` back as a command saw it (nullopt: the frame had none, so it is
 * removed), then tells the views. What commands that keep a keyframe's before and after use for
 * undo and redo, so neither solves again.
 */
void putKeyframe(Document *document, int frame, const std::optional<Keyframe> &keyframe);

} // namespace linea
