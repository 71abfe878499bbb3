#pragma once
// What one canvas frame measures (linea --bench-frames, the GUI tests), without GL headers.

namespace linea {

/** What a frame measures: nothing, its whole GL time, or each pass too (a glFinish between passes). */
enum class FrameTiming { Off, Total, Passes };

/** Milliseconds of one canvas frame, whole and by pass (measured with glFinish between passes). */
struct FrameTimes {
    double total = 0, scene = 0, backdrop = 0, antialias = 0, overlay = 0;
};

} // namespace linea
