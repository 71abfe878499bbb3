#pragma once
// Core's error messages in the user's language. Core stays free of Qt and speaks English
// ("stroke is 4.8 px long; draw a line of at least 12.0 px"); this table holds each message's
// English template with %1, %2 … for its variable parts, so lupdate extracts it and the UI
// shows core's message in the installed translation, numbers in the locale's format.

#include <QString>
#include <QStringList>

#include <string>

namespace linea {

struct Error;

/**
 * core's message translated: the first template that matches the whole message, its parts
 * translated in turn (a message nested in a "keyframes[2].strokes[0]: …" path), decimal numbers
 * in the current locale. A message with no template comes back unchanged (still English).
 */
QString coreMessage(const std::string &message);
QString coreMessage(const Error &error);

/** The English templates (for the test that checks every core message has one). */
QStringList coreMessageTemplates();

} // namespace linea
