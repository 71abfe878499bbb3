#pragma once
// files/: reading and writing .linea projects for the app, autosave and crash recovery.

#include "character/character.h"
#include "project/project.h"
#include "util/expected.h"

#include <QString>

namespace linea {

/** A project read from disk together with the character it names. */
struct LoadedProject {
    Project project;
    Character character;
};

/**
 * Reads a .linea file (core's loadProject) and loads its character; a relative character path
 * is taken relative to characterBaseDir, or to the file's folder when that is empty.
 * Errors are core's messages. `cancel`, when given, stops the character's import.
 */
Expected<LoadedProject> readProjectFile(const QString &path, const QString &characterBaseDir = {},
                                        const std::atomic<bool> *cancel = nullptr);

/**
 * Saves atomically (core's saveProject). A relative character path, which is relative to
 * fromDir, is rewritten relative to the target's folder so the saved file still finds its rig.
 */
Status writeProjectFile(Project project, const QString &path, const QString &fromDir);

/** Relative character specs are relative to the project file's folder; "" for untitled projects. */
QString projectFolder(const QString &filePath);

/** The character spec as seen from toDir (builtin and absolute specs do not change). */
std::string rebaseCharacterSpec(const std::string &spec, const QString &fromDir, const QString &toDir);

} // namespace linea
