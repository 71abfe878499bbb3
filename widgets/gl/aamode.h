#pragma once
// How the canvas antialiases, chosen once it knows the GL (no GL headers: views and benches read it).

namespace linea {

enum class AaMode { None, Fxaa, Msaa };

/** MSAA on hardware, FXAA on llvmpipe / softpipe; LINEA_AA=none|fxaa|msaa overrides. */
AaMode chooseAaMode(const char *glRenderer);
const char *aaModeId(AaMode mode);

} // namespace linea
