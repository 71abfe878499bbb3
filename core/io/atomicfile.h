#pragma once
// io/: file formats and the file-system primitives they share (atomic replacement of a file).

#include "util/expected.h"

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string_view>

namespace linea {

/**
 * Replaces `target` with `data` so that a crash, a full disk or a killed process leaves either
 * the old file or the new one, never a mix: the data goes to a uniquely named temporary file in
 * the same folder, is flushed and fsync'ed, renamed over the target, and the folder is fsync'ed.
 * A new file gets the usual 0666 & ~umask permissions; a replaced file keeps its mode.
 * On failure the temporary file is removed, the previous file is untouched, and the Error names
 * the path and the system's reason ("No space left on device").
 */
Status writeFileAtomically(const std::filesystem::path &target, std::string_view data);

/**
 * Reads a whole file, or its first maxBytes + 1 bytes when it is longer (a pipe or a device
 * that never ends, such as /dev/zero, cannot exhaust memory); the Error names the path and the
 * system's reason.
 */
Expected<std::string> readFile(const std::filesystem::path &path,
                               std::size_t maxBytes = std::numeric_limits<std::size_t>::max() - 1);

/** True for the temporary names writeFileAtomically uses, so tests and tools can spot leftovers. */
bool isAtomicTempName(const std::filesystem::path &path);

} // namespace linea
