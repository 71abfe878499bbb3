#pragma once
// dialogs/: slow reads (a rig import, a project whose rig takes time) off the GUI thread, with a
// progress dialog that can cancel them.

#include "character/character.h"

#include <QString>

#include <atomic>
#include <exception>
#include <functional>
#include <optional>

class QWidget;

namespace linea {

/**
 * Runs `job` on a worker thread while the GUI keeps painting; past `showAfterMs` a window-modal
 * busy dialog with `label` and Cancel appears (a quick job shows nothing). Cancel sets the flag
 * and waits for the job to return (with importCharacter within 50 ms: the child process is
 * killed). False when the user cancelled, whatever the job did.
 */
bool runJobWithProgress(QWidget *parent, const QString &label,
                        const std::function<void(const std::atomic<bool> &cancel)> &job,
                        int showAfterMs = 400);

/** runJobWithProgress for a job giving Expected<T>: nullopt when cancelled; a throw is an error. */
template <typename T>
std::optional<Expected<T>> runWithProgress(QWidget *parent, const QString &label,
                                           const std::function<Expected<T>(const std::atomic<bool> &)> &job,
                                           int showAfterMs = 400)
{
    std::optional<Expected<T>> result;
    const auto run = [&](const std::atomic<bool> &cancel) {
        try {
            result.emplace(job(cancel));
        } catch (const std::exception &e) { // an exception escaping a std::thread ends the app
            result.emplace(makeError(e.what()));
        }
    };
    if (!runJobWithProgress(parent, label, run, showAfterMs))
        return std::nullopt;
    return result;
}

/** importCharacter(absolute path) through runWithProgress; nullopt when cancelled. */
std::optional<Expected<Character>> importCharacterWithProgress(QWidget *parent, const QString &path);

} // namespace linea
