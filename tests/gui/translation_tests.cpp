// The French UI: Linea's translation is embedded and chosen by the language setting.
#include <catch2/catch.hpp>

#include "coremessages.h"
#include "document.h"
#include "dialogs/importcharacterdialog.h"
#include "files/autosave.h"
#include "files/filecontroller.h"
#include "canvas/framebench.h"
#include "language.h"
#include "mainwindow.h"
#include "canvas/sketchcanvas.h"
#include "timeline/timelinepanel.h"
#include "timeline/timelineview.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMouseEvent>
#include <QRegularExpression>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>

using namespace linea;

namespace {
QStringList menuTitles(const MainWindow &window)
{
    QStringList titles;
    for (const QAction *action : window.menuBar()->actions())
        titles << QString(action->text()).remove(QLatin1Char('&')); // accelerators may move
    return titles;
}

QStringList fileMenuEntries(const MainWindow &window)
{
    QStringList entries;
    const QAction *file = window.menuBar()->actions().value(0);
    if (file && file->menu())
        for (const QAction *action : file->menu()->actions())
            entries << QString(action->text()).remove(QLatin1Char('&'));
    return entries;
}
} // namespace

TEST_CASE("the French UI translates the menus", "[i18n]")
{
    QStandardPaths::setTestModeEnabled(true);
    Translations translations;
    REQUIRE(translations.install(localeFor(Language::French)));
    {
        Document document;
        document.setCharacter(makeMannequin());
        MainWindow window(&document);
        const QStringList titles = menuTitles(window);
        CAPTURE(titles);
        REQUIRE(titles.value(0) == QString::fromUtf8("Fichier"));
        REQUIRE(titles.contains(QString::fromUtf8("Édition")));
        REQUIRE(titles.contains(QString::fromUtf8("Affichage")));
        const QStringList file = fileMenuEntries(window);
        CAPTURE(file);
        REQUIRE(file.contains(QString::fromUtf8("Nouveau")));
        REQUIRE(file.contains(QString::fromUtf8("Enregistrer")));
        REQUIRE(window.windowTitle().startsWith(QString::fromUtf8("Sans titre[*]")));
        // Classes in namespace linea look their strings up under "linea::Class": the timeline and
        // the recovery prompt were English while their entries sat under "TimelinePanel" and
        // "FileController" (lupdate run without the include paths that show the namespace).
        QStringList timeline;
        for (const QLabel *label : window.timeline()->findChildren<QLabel *>())
            timeline << label->text();
        for (const QSpinBox *box : window.timeline()->findChildren<QSpinBox *>())
            timeline << box->suffix();
        CAPTURE(timeline);
        CHECK(timeline.contains(QString::fromUtf8("Durée :")));
        CHECK(timeline.contains(QString::fromUtf8("Cadence :")));
        CHECK(timeline.contains(QString::fromUtf8(" images")));
        CHECK(timeline.contains(QString::fromUtf8("Image 0 / 0–47 (48 images)")));
        CHECK(FileController::tr("Recover Unsaved Work") == QString::fromUtf8("Récupérer le travail non enregistré"));
        CHECK(TimelineView::tr("There is no keyframe here to delete.") ==
              QString::fromUtf8("Il n’y a pas de clé à supprimer ici."));
        CHECK(ImportCharacterDialog::tr("Import Character") == QString::fromUtf8("Importer un personnage"));
        window.autosave()->finish();
    }
    translations.remove();
    Document document;
    MainWindow english(&document);
    REQUIRE(menuTitles(english).value(0) == QStringLiteral("File"));
    english.autosave()->finish();
}

TEST_CASE("English needs no translation and an unknown language falls back to English", "[i18n]")
{
    Translations translations;
    REQUIRE(translations.install(localeFor(Language::English)));
    REQUIRE(QCoreApplication::translate("linea::MainWindow", "&File") == QStringLiteral("&File"));
    REQUIRE_FALSE(translations.install(QLocale(QLocale::Japanese)));
    REQUIRE(QCoreApplication::translate("linea::MainWindow", "&File") == QStringLiteral("&File"));
    translations.remove();
}

namespace {
std::string text(const QString &s)
{
    return s.toStdString();
}

/** The string literals of every makeError(...) call in a core source file. */
QStringList coreErrorLiterals(const QString &file)
{
    QFile f(file);
    REQUIRE(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    QStringList literals;
    static const QRegularExpression literal(QStringLiteral(R"re("((?:[^"\\]|\\.)*)")re"));
    for (qsizetype at = text.indexOf("makeError("); at >= 0; at = text.indexOf("makeError(", at + 1)) {
        qsizetype end = at + 10;
        for (int depth = 1; depth > 0 && end < text.size(); ++end) { // the call's balanced parentheses
            if (text[end] == '"') {
                for (++end; end < text.size() && text[end] != '"'; ++end)
                    end += text[end] == '\\';
            } else {
                depth += text[end] == '(' ? 1 : text[end] == ')' ? -1 : 0;
            }
        }
        const QString call = text.mid(at, end - at);
        for (auto m = literal.globalMatch(call); m.hasNext();)
            literals << m.next().captured(1).replace(QStringLiteral("\\\""), QStringLiteral("\""));
    }
    return literals;
}
} // namespace

TEST_CASE("every core message that reaches the status bar has a French translation", "[i18n]")
{
    // The core folders whose refusals the canvas and the timeline show (strokes, the solver,
    // keyframe and stroke edits) and the file and rig errors the dialogs show. A new message there
    // needs its template in widgets/coremessages.cpp.
    const QString core = QStringLiteral(LINEA_SOURCE_DIR "/core/");
    QStringList files = {core + "anim/keyframeops.cpp",      core + "anim/strokeops.cpp",
                         core + "anim/posedata.cpp",         core + "io/atomicfile.cpp",
                         core + "character/assimpimport.cpp", core + "character/assimpskeleton.cpp",
                         core + "character/character.cpp",    core + "character/characterwire.cpp", core + "anim/pinops.cpp",
                         core + "anim/poseops.cpp",          core + "anim/breakdown.cpp"};
    for (const QString &folder : {QStringLiteral("stroke"), QStringLiteral("solve")})
        for (const QString &name : QDir(core + folder).entryList({"*.cpp"}))
            files << core + folder + "/" + name;
    const QStringList templates = coreMessageTemplates();
    QStringList missing;
    int checked = 0;
    for (const QString &file : files)
        for (const QString &piece : coreErrorLiterals(file)) {
            // Path fragments (".strokes[", "]: ") join a nested message; they have no words.
            if (piece.trimmed().size() < 4 || piece.startsWith('.'))
                continue;
            ++checked;
            bool found = false;
            for (const QString &t : templates)
                found = found || t.contains(piece);
            if (!found)
                missing << QFileInfo(file).fileName() + ": \"" + piece + "\"";
        }
    INFO(missing.join(" | ").toStdString());
    CHECK(checked > 40);
    CHECK(missing.isEmpty());

    QStandardPaths::setTestModeEnabled(true);
    Translations translations;
    REQUIRE(translations.install(localeFor(Language::French)));
    QStringList untranslated;
    for (const QString &t : templates)
        if (QCoreApplication::translate("CoreMessage", t.toUtf8().constData()) == t)
            untranslated << t;
    INFO(untranslated.join(" | ").toStdString());
    CHECK(untranslated.isEmpty());
    // Numbers in the French form, a message nested in a path translated in turn.
    CHECK(text(coreMessage(std::string("stroke is 4.8 px long; draw a line of at least 8.0 px"))) == "le trait mesure 4,8 px ; tracez une ligne d’au moins 8,0 px");
    CHECK(text(coreMessage(std::string("keyframes[2].strokes[0]: stroke has 1 point; draw a longer line"))) == "keyframes[2].strokes[0] : le trait n’a qu’un point ; tracez une ligne plus longue");
    CHECK(text(coreMessage(std::string("a message core has no template for"))) == "a message core has no template for");
    translations.remove();
    CHECK(text(coreMessage(std::string("stroke is 4.8 px long; draw a line of at least 8.0 px"))) == "stroke is 4.8 px long; draw a line of at least 8.0 px");
}

TEST_CASE("refusals reach the French status bar in French, undo entries in proper plurals", "[i18n]")
{
    QStandardPaths::setTestModeEnabled(true);
    Translations translations;
    REQUIRE(translations.install(localeFor(Language::French)));
    {
        Document document;
        document.setCharacter(makeMannequin());
        MainWindow window(&document);
        window.show();
        REQUIRE(waitForExposed(*window.canvas()));
        // A click-sized stroke on the canvas: the solver's refusal, through the canvas's signal.
        SketchCanvas &canvas = *window.canvas();
        const QPointF c(canvas.width() / 2.0, canvas.height() / 2.0);
        for (QEvent::Type type : {QEvent::MouseButtonPress, QEvent::MouseMove, QEvent::MouseButtonRelease}) {
            const QPointF at = type == QEvent::MouseButtonPress ? c : c + QPointF(4, 0);
            QMouseEvent event(type, at, canvas.mapToGlobal(at), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton,
                              type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton, Qt::NoModifier);
            QCoreApplication::sendEvent(&canvas, &event);
        }
        CHECK(text(window.statusBar()->currentMessage()) == "le trait mesure 4,0 px ; tracez une ligne d’au moins 8,0 px");
        // A length that would drop a keyframe: the timeline's refusal.
        REQUIRE(document.addKeyframe(20).isEmpty());
        window.timeline()->lengthBox()->setValue(10);
        CHECK(text(window.statusBar()->currentMessage()) ==
              "la clé de l’image 20 tomberait hors d’une séquence de 10 images ; déplacez-la ou supprimez-la d’abord");
        REQUIRE(document.addKeyframe(30).isEmpty());
        REQUIRE(document.moveKeyframes({20}, 1).isEmpty());
        CHECK(text(document.undoStack()->text(document.undoStack()->index() - 1)) == "Déplacer 1 clé");
        REQUIRE(document.moveKeyframes({21, 30}, 1).isEmpty());
        CHECK(text(document.undoStack()->text(document.undoStack()->index() - 1)) == "Déplacer 2 clés");
        window.autosave()->finish();
    }
    REQUIRE(translations.install(localeFor(Language::English)));
    Document document;
    document.setCharacter(makeMannequin());
    REQUIRE(document.addKeyframe(20).isEmpty());
    REQUIRE(document.addKeyframe(30).isEmpty());
    REQUIRE(document.moveKeyframes({20}, 1).isEmpty());
    CHECK(text(document.undoStack()->text(2)) == "Move 1 Keyframe");
    REQUIRE(document.removeKeyframes({21, 30}).isEmpty());
    CHECK(text(document.undoStack()->text(3)) == "Remove 2 Keyframes");
    translations.remove();
}

TEST_CASE("file errors in the French UI say what is wrong in French", "[i18n]")
{
    QStandardPaths::setTestModeEnabled(true);
    Translations translations;
    REQUIRE(translations.install(localeFor(Language::French)));
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    {
        Document document;
        document.setCharacter(makeMannequin());
        MainWindow window(&document);
        QStringList errors;
        window.files()->setErrorReporter([&](const QString &message) { errors << message; });
        QFile other(dir.filePath("notes.linea"));
        REQUIRE(other.open(QIODevice::WriteOnly));
        other.write(R"({"format": "something-else", "version": 1})");
        other.close();
        window.files()->openFile(dir.filePath("notes.linea"));
        REQUIRE(errors.size() == 1);
        INFO(errors.join(" | ").toStdString());
        CHECK(errors[0].contains(QString::fromUtf8("ce n’est pas un projet Linea")));
        CHECK_FALSE(errors[0].contains(QStringLiteral("this is not")));
        window.files()->openFile(dir.filePath("missing.linea"));
        REQUIRE(errors.size() == 2);
        CHECK(errors[1].contains(QString::fromUtf8("aucun fichier ou dossier de ce nom")));
        CHECK_FALSE(errors[1].contains(QStringLiteral("No such file")));
        window.autosave()->finish();
    }
    CHECK(text(coreMessage(std::string("cannot open '/tmp/x.fbx': no such file"))) ==
          "impossible d’ouvrir « /tmp/x.fbx » : ce fichier n’existe pas");
    CHECK(text(coreMessage(std::string("/tmp/a.linea: cannot save: cannot write: No space left on device"))) ==
          "/tmp/a.linea : impossible d’enregistrer : impossible d’écrire : plus de place sur le périphérique");
    translations.remove();
}
