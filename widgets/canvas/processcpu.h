#pragma once
// The frame benches' CPU clock (linea --bench-frames).

#include <ctime>

namespace linea {

/**
 * CPU time of the whole process, every thread, in milliseconds: on software GL (llvmpipe's
 * rasteriser threads) this is a frame's real cost even when other processes share the cores.
 */
inline double processCpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

} // namespace linea
