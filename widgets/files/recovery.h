#pragma once
// files/: offering, at start-up, the work a crashed session autosaved.

#include "files/autosave.h"

#include <functional>

namespace linea {

class FileController;

/** Asks whether to recover a candidate; true recovers, false discards it. */
using RecoveryPrompt = std::function<bool(const RecoveryCandidate &candidate)>;

/** The question the prompt asks: the project's full path (or "an untitled project") and when it was autosaved. */
QString recoveryQuestion(const RecoveryCandidate &candidate);

/**
 * Looks in dir for a crashed session's recovery file: the one for `path` when a path is given
 * (the file the user is opening; another file's, even of the same name, is never offered for
 * it), else the newest of any. When there is one, asks (a message box when `ask` is empty);
 * recovering loads it as a modified document under its original path, or untitled, so that
 * Save writes only the file it came from and an untitled project goes through Save As. Either
 * way the file is then removed; one that cannot be read is reported and kept aside as
 * "*.unreadable". Returns true when a project was recovered.
 */
bool offerRecovery(FileController &files, const QString &dir, const RecoveryPrompt &ask = {},
                   const QString &path = {});

} // namespace linea
