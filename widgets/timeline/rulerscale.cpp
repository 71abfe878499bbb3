#include "timeline/rulerscale.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace linea {

int rulerLabelStep(double pixelsPerFrame, double fps, double minPixels)
{
    const int second = std::max(1, static_cast<int>(std::lround(fps)));
    std::vector<int> steps;
    for (int decade = 1; decade <= 100000; decade *= 10)
        for (int m : {1, 2, 5})
            steps.push_back(m * decade);
    // Whole seconds replace the decimal steps above one second, so labels fall on seconds.
    steps.erase(std::remove_if(steps.begin(), steps.end(), [&](int s) { return 2 * s > second; }), steps.end());
    for (int seconds : {1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1800, 3600})
        steps.push_back(seconds * second);
    std::sort(steps.begin(), steps.end());
    for (int step : steps)
        if (step * pixelsPerFrame >= minPixels)
            return step;
    return steps.back();
}

int rulerTickStep(int labelStep, double pixelsPerFrame, double minPixels)
{
    // The finest divisor of the label step whose ticks stay minPixels apart.
    for (int tick = 1; tick <= labelStep; ++tick)
        if (labelStep % tick == 0 && tick * pixelsPerFrame >= minPixels)
            return tick;
    return labelStep;
}

} // namespace linea
