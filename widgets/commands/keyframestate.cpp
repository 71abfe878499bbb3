#include "keyframestate.h"

#include "document.h"

#include "anim/keyframeops.h"

namespace linea {

void putKeyframe(Document *document, int frame, const std::optional<Keyframe> &keyframe)
{
    Project &project = document->projectForEdit();
    const int index = findKeyframe(project, frame);
    if (keyframe && index >= 0)
        project.keyframes[index] = *keyframe;
    else if (keyframe)
        addKeyframe(project, *keyframe);
    else if (index >= 0)
        removeKeyframe(project, frame);
    emit document->keyframesChanged();
    document->projectEdited();
}

} // namespace linea
