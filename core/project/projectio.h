#pragma once

#include "project/project.h"
#include "util/expected.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace linea {

/**
 * Reads a .linea document (docs/project-format.md). Every problem is reported with the JSON path
 * of the field, e.g. "keyframes[0].interpolation: expected one of smooth, linear, step, ease_in, …".
 * Unknown fields are ignored, so files from a newer minor revision still open; a newer `version`
 * is refused. Keyframes come back sorted by frame and quaternions normalised.
 */
Expected<Project> parseProject(std::string_view json);

/** Reads and parses a file; error messages start with the path as given. */
Expected<Project> loadProject(const std::filesystem::path &path);

/**
 * The project as pretty JSON with a fixed key order and one point per line. Doubles are written
 * with the fewest digits that read back to the same value, so parseProject(serializeProject(p))
 * equals p, and serialising that again gives the same bytes. Keyframes are written by frame.
 */
std::string serializeProject(const Project &project);

/** Validates, serialises and writes atomically (io/atomicfile.h); the old file survives failures. */
Status saveProject(const Project &project, const std::filesystem::path &path);

/**
 * The checks parseProject applies after reading types: ranges, unique frames, usable cameras,
 * unit quaternions (within kUnitQuaternionTolerance). Messages name fields by JSON path, with
 * keyframes indexed as they are in `project.keyframes`.
 */
Status validateProject(const Project &project);

} // namespace linea
