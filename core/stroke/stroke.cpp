#include "stroke/stroke.h"

namespace linea {

const char *strokeKindId(StrokeKind kind)
{
    switch (kind) {
    case StrokeKind::LineOfAction:
        return "line_of_action";
    case StrokeKind::Secondary:
        return "secondary";
    }
    return "line_of_action";
}

std::optional<StrokeKind> strokeKindFromId(std::string_view id)
{
    for (StrokeKind k : {StrokeKind::LineOfAction, StrokeKind::Secondary})
        if (id == strokeKindId(k))
            return k;
    return std::nullopt;
}

} // namespace linea
