#include "project/project.h"

namespace linea {

const char *interpolationId(Interpolation i)
{
    switch (i) {
    case Interpolation::Smooth:
        return "smooth";
    case Interpolation::Linear:
        return "linear";
    case Interpolation::Step:
        return "step";
    case Interpolation::EaseIn:
        return "ease_in";
    case Interpolation::EaseOut:
        return "ease_out";
    case Interpolation::EaseInOut:
        return "ease_in_out";
    }
    return "smooth";
}

std::optional<Interpolation> interpolationFromId(std::string_view id)
{
    for (Interpolation i : kInterpolations)
        if (id == interpolationId(i))
            return i;
    return std::nullopt;
}

} // namespace linea
