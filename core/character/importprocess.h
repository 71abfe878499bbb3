#pragma once
// character/: rig files are read by the linea-import program, not in the app: Assimp 5.2.5
// crashes and hangs on some damaged files, and then only that process ends (docs/robustness.md).

#include <filesystem>
#include <string>

namespace linea {

/**
 * The program importCharacter runs: $LINEA_IMPORT when set, else linea-import in the running
 * executable's folder (it is built and installed beside linea and linea-cli).
 */
std::filesystem::path importProgram();

/**
 * linea-import's job: reads the rig at `path` in this process, without finishCharacter (the
 * app derives the humanoid map and body lines itself), and encodes it, or the error, for the
 * pipe (characterwire.h).
 */
std::string importRigForPipe(const std::filesystem::path &path);

/** The address-space limit linea-import sets itself (not in sanitizer builds): 4 GiB. */
constexpr unsigned long long kImportMemoryLimitBytes = 4ull << 30;

} // namespace linea
