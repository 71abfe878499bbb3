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
    }
    return "smooth";
}

std::optional<Interpolation> interpolationFromId(std::string_view id)
{
    for (Interpolation i : {Interpolation::Smooth, Interpolation::Linear, Interpolation::Step})
        if (id == interpolationId(i))
            return i;
    return std::nullopt;
}

} // namespace linea
