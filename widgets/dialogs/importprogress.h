#pragma once
// dialogs/: a rig import off the GUI thread, with a progress dialog that can cancel it.

#include "character/character.h"

#include <QString>

#include <atomic>
#include <functional>
#include <optional>

class QWidget;

namespace linea {

/** A job that returns a character and stops soon after `cancel` turns true. */
using CancellableImport = std::function<Expected<Character>(const std::atomic<bool> &cancel)>;

/**
 * Runs `job` on a worker thread while the GUI keeps painting; past `showAfterMs` a window-modal
 * busy dialog with `label` and Cancel appears (a quick import shows nothing). Cancel sets the
 * flag, waits for the job to return (with importCharacter within 50 ms: the child process is
 * killed) and gives nullopt, whatever the job returned.
 */
std::optional<Expected<Character>> runImportWithProgress(QWidget *parent, const QString &label,
                                                         const CancellableImport &job, int showAfterMs = 400);

/** importCharacter(absolute path) through runImportWithProgress; nullopt when cancelled. */
std::optional<Expected<Character>> importCharacterWithProgress(QWidget *parent, const QString &path);

} // namespace linea
