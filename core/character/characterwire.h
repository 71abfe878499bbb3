#pragma once
// character/: an imported character as bytes, to pass it from the import process to the app.

#include "character/character.h"

#include <string>
#include <string_view>

namespace linea {

/**
 * Encodes what an import produced: its error, or the character's spec, skeleton and meshes (the
 * humanoid map, body lines and height are not sent: the receiver derives them with
 * finishCharacter). Same machine, same build: raw host byte order.
 */
std::string encodeImportResult(const Expected<Character> &result);

/**
 * Decodes encodeImportResult's bytes: the rig, or the import's own error message as it was sent.
 * Bytes cut short or malformed, or meshes indexing past their vertices or joints, are an error
 * "cannot import 'FILE': ..." naming `file`.
 */
Expected<Character> decodeImportResult(std::string_view bytes, const std::string &file = "?");

} // namespace linea
