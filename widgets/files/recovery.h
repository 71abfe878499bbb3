#pragma once
// files/: offering, at start-up, the work a crashed session autosaved.

#include "files/autosave.h"

#include <functional>

namespace linea {

class FileController;

/** Asks whether to recover a candidate; true recovers, false discards it. */
using RecoveryPrompt = std::function<bool(const RecoveryCandidate &candidate)>;

/**
 * Looks in dir for a crashed session's recovery file (findRecovery). When there is one, asks
 * (a message box when `ask` is empty); recovering loads it as a modified document under its
 * original path (or untitled). Either way the file is then removed; one that cannot be read is
 * reported and kept aside as "*.unreadable". Returns true when a project was recovered.
 */
bool offerRecovery(FileController &files, const QString &dir, const RecoveryPrompt &ask = {});

} // namespace linea
