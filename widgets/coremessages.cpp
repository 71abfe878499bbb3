#include "coremessages.h"

#include "util/expected.h"

#include <QCoreApplication>
#include <QLocale>
#include <QRegularExpression>

#include <vector>

namespace linea {

namespace {

// Most specific first: the first template that matches the whole message wins. Keep each text
// exactly as core builds it (core/stroke, core/solve, core/anim); the GUI test "every core
// message that reaches the status bar has a translation" compares the two.
const char *const kTemplates[] = {
    // core/stroke/strokeprep.cpp
    QT_TRANSLATE_NOOP("CoreMessage", "stroke has no points; draw a line"),
    QT_TRANSLATE_NOOP("CoreMessage", "stroke point %1 is not a finite number"),
    QT_TRANSLATE_NOOP("CoreMessage", "stroke has 1 point; draw a longer line"),
    QT_TRANSLATE_NOOP("CoreMessage", "stroke has 1 distinct point; draw a longer line"),
    QT_TRANSLATE_NOOP("CoreMessage", "stroke has %1 points; Linea takes strokes of up to %2"),
    QT_TRANSLATE_NOOP("CoreMessage", "stroke is %1 px long; draw a line of at least %2 px"),
    // core/solve/bodylinechoice.cpp
    QT_TRANSLATE_NOOP("CoreMessage", "the stroke's camera has a non-finite value"),
    QT_TRANSLATE_NOOP("CoreMessage", "the stroke's camera eye and target are the same point"),
    QT_TRANSLATE_NOOP("CoreMessage", "the stroke's camera field of view must be between 0.1 and 179 degrees"),
    QT_TRANSLATE_NOOP("CoreMessage", "the stroke's viewport must be at least 1 x 1 pixels"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "unknown body line '%1' for this character; use auto or an id from 'linea-cli chains'"),
    QT_TRANSLATE_NOOP("CoreMessage", "the character has no body lines"),
    QT_TRANSLATE_NOOP("CoreMessage", "no body line keeps enough free bones for this secondary stroke"),
    QT_TRANSLATE_NOOP("CoreMessage", "the starting pose does not match the character"),
    // core/solve/posesolver.cpp
    QT_TRANSLATE_NOOP("CoreMessage", "the solver needs a skeleton and a fitted stroke"),
    QT_TRANSLATE_NOOP("CoreMessage", "the body line has no bone"),
    QT_TRANSLATE_NOOP("CoreMessage", "the body line has %1 joints; the solver takes at most %2"),
    QT_TRANSLATE_NOOP("CoreMessage", "the starting pose does not match the skeleton"),
    QT_TRANSLATE_NOOP("CoreMessage", "the stroke is too short to solve for"),
    QT_TRANSLATE_NOOP("CoreMessage", "the body line names a joint the skeleton does not have"),
    QT_TRANSLATE_NOOP("CoreMessage", "the body line is not a chain of parent and child joints"),
    QT_TRANSLATE_NOOP("CoreMessage", "a body line's tip does not ride with the joint it ends at"),
    QT_TRANSLATE_NOOP("CoreMessage", "every bone of the body line has zero length"),
    QT_TRANSLATE_NOOP("CoreMessage", "no bone of this body line is free to move"),
    QT_TRANSLATE_NOOP("CoreMessage", "the stroke is too far from the character to pose it: draw over or near the body"),
    // core/solve/strokehistory.cpp (the path is kept as it is: it names a field of the file)
    QT_TRANSLATE_NOOP("CoreMessage", "%1.strokes[%2]: %3"),
    QT_TRANSLATE_NOOP("CoreMessage", "%1: the pose has a non-finite value"),
    // core/anim/keyframeops.cpp
    QT_TRANSLATE_NOOP("CoreMessage",
                      "frame %1 is outside the sequence (0 to %2); lengthen the sequence first"),
    QT_TRANSLATE_NOOP("CoreMessage", "frame %1 already has a keyframe; pick a free frame"),
    QT_TRANSLATE_NOOP("CoreMessage", "fps must be between 1 and 1000"),
    QT_TRANSLATE_NOOP("CoreMessage", "the sequence length must be between 1 and 1000000 frames"),
    QT_TRANSLATE_NOOP(
        "CoreMessage",
        "the keyframe at frame %1 would fall outside a sequence of %2 frames; move or remove it first"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "keyframes must be sorted with unique frames (frame %1 follows frame %2)"),
    QT_TRANSLATE_NOOP("CoreMessage", "keyframe %1: %2"),
    // core/anim/strokeops.cpp
    QT_TRANSLATE_NOOP("CoreMessage", "there is no keyframe at frame %1; add one first"),
    QT_TRANSLATE_NOOP("CoreMessage", "there is no keyframe at frame %1"),
    QT_TRANSLATE_NOOP("CoreMessage", "no keyframe number %1"),
    QT_TRANSLATE_NOOP("CoreMessage", "the keyframe at frame %1 has no stroke to remove"),
    // core/anim/poseops.cpp, breakdown.cpp
    QT_TRANSLATE_NOOP("CoreMessage",
                      "the pose does not fit this character (%1 joints for its %2); copy a pose of this character"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "no keys on both sides of frame %1 to break down between; add a key before and after it"),
    QT_TRANSLATE_NOOP("CoreMessage", "no keys on both sides of frame %1 to break down between; add a key before it"),
    QT_TRANSLATE_NOOP("CoreMessage", "no keys on both sides of frame %1 to break down between; add a key after it"),
    QT_TRANSLATE_NOOP("CoreMessage", "the breakdown's favour must be between 0 and 100 %"),
    // core/project/projectio.cpp, projectreader.cpp: opening and saving a project
    QT_TRANSLATE_NOOP("CoreMessage", "%1: format: missing; this is not a Linea project"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "%1: format: expected \"linea-project\", got %2; this is not a Linea project"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "%1: version %2 is newer than this Linea understands (%3); update Linea"),
    QT_TRANSLATE_NOOP("CoreMessage", "%1: not saved: %2"),
    // core/io/atomicfile.cpp; the last part is the system's reason (strerror), below
    QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot open: %2"),
    QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot read: %2"),
    QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot save over a folder: %2"),
    QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot save: %2: %3"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot copy the old file's permissions"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot write"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot flush to disk"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot close"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot replace the file"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot create a file in %1"),
    QT_TRANSLATE_NOOP("CoreMessage", "No such file or directory"),
    QT_TRANSLATE_NOOP("CoreMessage", "Permission denied"),
    QT_TRANSLATE_NOOP("CoreMessage", "Is a directory"),
    QT_TRANSLATE_NOOP("CoreMessage", "Not a directory"),
    QT_TRANSLATE_NOOP("CoreMessage", "No space left on device"),
    QT_TRANSLATE_NOOP("CoreMessage", "Read-only file system"),
    QT_TRANSLATE_NOOP("CoreMessage", "Disk quota exceeded"),
    QT_TRANSLATE_NOOP("CoreMessage", "File name too long"),
    // core/character: importing a rig (Assimp's own messages stay as Assimp words them)
    QT_TRANSLATE_NOOP("CoreMessage", "cannot open '%1': no such file"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot open '%1': it is a directory, not a rig file"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot open '%1': permission denied or unreadable"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot import '%1': the file is empty"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot import '%1': cancelled"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot import '%1': no data"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "cannot import '%1': cannot start the import program %2 (%3); it is installed "
                      "beside Linea, or named by LINEA_IMPORT"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "cannot import '%1': Assimp was still reading it after %2 and was stopped; "
                      "the file is damaged or too large for %3"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "cannot import '%1': Assimp crashed reading it (%2); the file is damaged or "
                      "uses something %3 cannot read. Nothing else was changed"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "'%1' has no skeleton: no mesh has bones and no node hierarchy holds joints; "
                      "Linea needs a rigged character (BVH, FBX, glTF, Collada, .x)"),
    QT_TRANSLATE_NOOP("CoreMessage", "%1: the skeleton has no bones to pose (a single joint)"),
    QT_TRANSLATE_NOOP("CoreMessage", "unknown built-in character '%1' (the built-in one is %2)"),
    QT_TRANSLATE_NOOP("CoreMessage", "the character spec is empty; give builtin:mannequin or a rig file"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "cannot import '%1': the import program's answer was cut short or malformed"),
    // core/character/assimpskeleton.cpp, core/skeleton/skeleton.cpp: the rig limits
    QT_TRANSLATE_NOOP(
        "CoreMessage",
        "cannot import '%1': its nodes nest more than %2 deep; Linea poses chains of up to %3 joints"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot import '%1': it has %2 joints; Linea poses rigs of up to %3"),
    QT_TRANSLATE_NOOP("CoreMessage", "the skeleton has %1 joints; Linea poses rigs of up to %2"),
    QT_TRANSLATE_NOOP("CoreMessage",
                      "joint %1 is more than %2 joints below its root; Linea poses chains of up to that"),
    QT_TRANSLATE_NOOP("CoreMessage", "cannot import '%1': %2"),
    // core/anim/pinops.cpp
    QT_TRANSLATE_NOOP("CoreMessage", "a pin needs a joint and a finite position"),
    QT_TRANSLATE_NOOP("CoreMessage", "the keyframe at frame %1 has no pin on %2"),
    // core/anim/posedata.cpp
    QT_TRANSLATE_NOOP("CoreMessage", "the pose names a joint the character does not have: %1"),
    QT_TRANSLATE_NOOP("CoreMessage", "the pose names joints the character does not have: %1"),
};

struct Pattern {
    const char *source;
    QRegularExpression regex;
};

/** "stroke is %1 px long" -> ^stroke is (.+?) px long$, anchored so a template matches whole. */
QRegularExpression patternFor(const QString &text)
{
    QString regex = QRegularExpression::escape(text); // escapes '%' too: "%1" becomes "\%1"
    static const QRegularExpression marker(QStringLiteral("\\\\%\\d"));
    regex.replace(marker, QStringLiteral("(.+?)"));
    return QRegularExpression(QLatin1Char('^') + regex + QLatin1Char('$'),
                              QRegularExpression::DotMatchesEverythingOption);
}

const std::vector<Pattern> &patterns()
{
    static const std::vector<Pattern> all = [] {
        std::vector<Pattern> out;
        for (const char *text : kTemplates)
            out.push_back({text, patternFor(QString::fromUtf8(text))});
        return out;
    }();
    return all;
}

/** A decimal like "4.8" in the locale's form ("4,8" in French); anything else as it is. */
QString localised(const QString &part)
{
    static const QRegularExpression decimal(QStringLiteral("^-?\\d+\\.(\\d+)$"));
    const QRegularExpressionMatch m = decimal.match(part);
    if (!m.hasMatch())
        return part;
    return QLocale().toString(part.toDouble(), 'f', int(m.capturedLength(1)));
}

QString translated(const QString &message, int depth)
{
    if (depth > 4) // templates nest a message in a path at most a few levels deep
        return message;
    for (const Pattern &pattern : patterns()) {
        const QRegularExpressionMatch m = pattern.regex.match(message);
        if (!m.hasMatch())
            continue;
        QString text = QCoreApplication::translate("CoreMessage", pattern.source);
        QStringList parts;
        for (int i = 1; i <= m.lastCapturedIndex(); ++i)
            parts << localised(translated(m.captured(i), depth + 1));
        // One multi-argument arg() so a part that itself holds "%1" is not substituted again.
        switch (parts.size()) {
        case 0:
            return text;
        case 1:
            return text.arg(parts[0]);
        case 2:
            return text.arg(parts[0], parts[1]);
        default:
            return text.arg(parts[0], parts[1], parts[2]);
        }
    }
    return message;
}

} // namespace

QString coreMessage(const std::string &message)
{
    return translated(QString::fromStdString(message), 0);
}

QString coreMessage(const Error &error)
{
    return coreMessage(error.message);
}

QStringList coreMessageTemplates()
{
    QStringList out;
    for (const char *text : kTemplates)
        out << QString::fromUtf8(text);
    return out;
}

} // namespace linea
