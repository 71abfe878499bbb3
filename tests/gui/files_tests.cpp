// Files and safety: save / reopen, the modified flag in the title, failed saves and opens,
// unsaved-changes prompts, autosave and the recovery of a crashed session.
#include <catch2/catch.hpp>

#include "document.h"
#include "files/autosave.h"
#include "files/filecontroller.h"
#include "files/projectfile.h"
#include "files/recovery.h"
#include "mainwindow.h"
#include "project/projectio.h"
#include "settings.h"
#include "solve/strokehistory.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProgressDialog>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>

#include <chrono>

using namespace linea;

namespace {

const QString kTwoKeyframes = QStringLiteral(LINEA_TEST_DATA_DIR "/two_keyframes.linea");

QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

/** A FileController whose errors and prompts are recorded instead of shown. */
struct Harness {
    Document document;
    Settings settings;
    FileController files;
    QStringList errors;
    int prompts = 0;
    FileController::SaveChoice answer = FileController::SaveChoice::Cancel;

    explicit Harness(const QString &iniFile) : settings(iniFile), files(&document, &settings, nullptr)
    {
        files.setErrorReporter([this](const QString &message) { errors << message; });
        files.setSavePrompt([this] {
            ++prompts;
            return answer;
        });
    }
};

/** A project that differs from the file on disk: one more keyframe. */
void editProject(Document &document)
{
    REQUIRE(document.addKeyframe(30).isEmpty());
    REQUIRE_FALSE(document.undoStack()->isClean());
}

} // namespace

TEST_CASE("a saved project reopens identical to what was saved", "[files]")
{
    QTemporaryDir dir;
    Harness h(dir.filePath("settings.ini"));
    REQUIRE(h.files.openFile(kTwoKeyframes));
    REQUIRE(h.document.filePath() == QFileInfo(kTwoKeyframes).absoluteFilePath());
    REQUIRE(h.document.undoStack()->isClean());
    editProject(h.document);
    const std::string edited = serializeProject(h.document.project());

    const QString path = dir.filePath("saved.linea");
    REQUIRE(h.files.saveTo(path));
    REQUIRE(h.errors.isEmpty());
    REQUIRE(h.document.undoStack()->isClean());
    REQUIRE(h.document.filePath() == path);
    REQUIRE(h.settings.recentFiles().constFirst() == path);

    Harness reopened(dir.filePath("settings2.ini"));
    REQUIRE(reopened.files.openFile(path));
    REQUIRE(serializeProject(reopened.document.project()) == edited);
    REQUIRE(reopened.document.project().keyframes.size() == 3);
    REQUIRE(reopened.document.character() != nullptr);
}

TEST_CASE("the window title shows * while the project has unsaved changes", "[files]")
{
    QStandardPaths::setTestModeEnabled(true);
    QTemporaryDir dir;
    Document document;
    document.setCharacter(makeMannequin());
    MainWindow window(&document);
    window.files()->setErrorReporter([](const QString &message) { FAIL(message.toStdString()); });
    REQUIRE(window.windowTitle().startsWith(FileController::tr("Untitled") + "[*]"));
    REQUIRE_FALSE(window.isWindowModified());

    editProject(document);
    REQUIRE(window.isWindowModified());
    const QString path = dir.filePath("jump.linea");
    REQUIRE(window.files()->saveTo(path));
    REQUIRE_FALSE(window.isWindowModified());
    REQUIRE(window.windowTitle().startsWith("jump.linea[*]"));

    document.undoStack()->undo(); // back before the save: modified again
    REQUIRE(window.isWindowModified());
    window.autosave()->finish();
}

TEST_CASE("a failed save keeps the document, its path and its modified state and says why", "[files]")
{
    QTemporaryDir dir;
    Harness h(dir.filePath("settings.ini"));
    REQUIRE(h.files.openFile(kTwoKeyframes));
    editProject(h.document);
    const std::string before = serializeProject(h.document.project());
    // The target's folder is a regular file, so no write can succeed (even as root).
    QFile blocker(dir.filePath("not-a-folder"));
    REQUIRE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    const QString target = dir.filePath("not-a-folder/scene.linea");

    REQUIRE_FALSE(h.files.saveTo(target));
    REQUIRE(h.errors.size() == 1);
    REQUIRE(h.errors[0].contains("not-a-folder"));
    REQUIRE_FALSE(h.document.undoStack()->isClean());
    REQUIRE(h.document.filePath() == QFileInfo(kTwoKeyframes).absoluteFilePath());
    REQUIRE(serializeProject(h.document.project()) == before);
    REQUIRE_FALSE(QFileInfo::exists(target));
}

TEST_CASE("opening a broken file reports core's message and keeps the open project", "[files]")
{
    QTemporaryDir dir;
    Harness h(dir.filePath("settings.ini"));
    REQUIRE(h.files.openFile(kTwoKeyframes));
    editProject(h.document);
    const std::string before = serializeProject(h.document.project());

    REQUIRE_FALSE(h.files.openFile(QStringLiteral(LINEA_TEST_DATA_DIR "/bad/bad_interpolation.linea")));
    REQUIRE(h.errors.size() == 1);
    REQUIRE(h.errors[0].contains("interpolation"));
    REQUIRE(h.prompts == 0); // a file that cannot be read never asks to discard the open one
    REQUIRE(serializeProject(h.document.project()) == before);
    REQUIRE_FALSE(h.document.undoStack()->isClean());
}

TEST_CASE("opening a project whose rig is slow to import shows progress, and Cancel keeps the open project",
          "[files]")
{
    // CMU 01_01 with its motion repeated 30 times (~62 MB): Assimp reads it for more than a second.
    QTemporaryDir dir;
    const QByteArray source = readAll(QStringLiteral(LINEA_ASSIMP_MODELS "/BVH/01_01.bvh"));
    const qsizetype motion = source.indexOf("MOTION");
    REQUIRE(motion > 0);
    const QList<QByteArray> lines = source.mid(motion).split('\n');
    QByteArray frames;
    int count = 0;
    for (int repeat = 0; repeat < 30; ++repeat)
        for (qsizetype i = 3; i < lines.size(); ++i)
            if (!lines[i].trimmed().isEmpty()) {
                frames += lines[i] + '\n';
                ++count;
            }
    QFile rig(dir.filePath("slow.bvh"));
    REQUIRE(rig.open(QIODevice::WriteOnly));
    rig.write(source.left(motion) + "MOTION\nFrames: " + QByteArray::number(count) + "\nFrame Time: 0.008333\n" +
              frames);
    rig.close();
    QByteArray project = readAll(kTwoKeyframes);
    project.replace("\"builtin:mannequin\"", "\"slow.bvh\"");
    QFile file(dir.filePath("slow.linea"));
    REQUIRE(file.open(QIODevice::WriteOnly));
    file.write(project);
    file.close();

    Harness h(dir.filePath("settings.ini"));
    REQUIRE(h.files.openFile(kTwoKeyframes));
    const std::string before = serializeProject(h.document.project());
    // Waits for the dialog, not a fixed 900 ms: on a loaded machine its own delay runs late.
    bool shown = false, clicked = false;
    QTimer probe;
    QObject::connect(&probe, &QTimer::timeout, [&] {
        for (QWidget *w : QApplication::topLevelWidgets())
            if (auto *progress = qobject_cast<QProgressDialog *>(w); !clicked && progress && progress->isVisible()) {
                shown = progress->labelText().contains(QStringLiteral("slow.linea"));
                if (auto *cancel = progress->findChild<QPushButton *>()) {
                    clicked = true;
                    cancel->click(); // what the user does (QProgressDialog::cancel() emits nothing)
                }
            }
    });
    probe.start(10);
    const auto start = std::chrono::steady_clock::now();
    CHECK_FALSE(h.files.openFile(dir.filePath("slow.linea")));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(shown);
    CHECK(seconds < 30); // generous: uncancelled, the open goes through (then the check above fails)
    CHECK(h.errors.isEmpty()); // cancelled: nothing to report
    CHECK(serializeProject(h.document.project()) == before);
    CHECK(h.document.filePath() == kTwoKeyframes);
}

TEST_CASE("New asks about unsaved changes and Cancel keeps them", "[files]")
{
    QTemporaryDir dir;
    Harness h(dir.filePath("settings.ini"));
    REQUIRE(h.files.openFile(kTwoKeyframes));
    editProject(h.document);

    h.answer = FileController::SaveChoice::Cancel;
    REQUIRE_FALSE(h.files.newProject());
    REQUIRE(h.prompts == 1);
    REQUIRE(h.document.project().keyframes.size() == 3);

    h.answer = FileController::SaveChoice::Discard;
    REQUIRE(h.files.newProject());
    REQUIRE(h.prompts == 2);
    REQUIRE(h.document.project().keyframes.empty());
    REQUIRE(h.document.filePath().isEmpty());
    REQUIRE(h.document.undoStack()->isClean());
    REQUIRE(h.document.undoStack()->count() == 0);
}

TEST_CASE("Open asks about unsaved changes before the file is picked, and once", "[files]")
{
    QTemporaryDir dir;
    Harness h(dir.filePath("settings.ini"));
    REQUIRE(h.files.openFile(kTwoKeyframes));
    editProject(h.document);
    int promptsWhenPicked = -1, picks = 0;
    h.files.setFileChooser([&](bool forSave) {
        REQUIRE_FALSE(forSave);
        promptsWhenPicked = h.prompts;
        ++picks;
        return QString(kTwoKeyframes);
    });
    h.answer = FileController::SaveChoice::Cancel;
    CHECK_FALSE(h.files.open());
    CHECK(h.prompts == 1);
    CHECK(picks == 0); // cancelled before any file dialog
    CHECK(h.document.project().keyframes.size() == 3);

    h.answer = FileController::SaveChoice::Discard;
    CHECK(h.files.open());
    CHECK(promptsWhenPicked == 2); // asked, then picked (issue 28, item 16)
    CHECK(h.prompts == 2);         // not asked again once the file is read
    CHECK(h.document.project().keyframes.size() == 2);
}

TEST_CASE("Save As starts where the last project was saved, not where one was opened", "[files]")
{
    QTemporaryDir dir;
    QStandardPaths::setTestModeEnabled(true);
    Harness h(dir.filePath("settings.ini"));
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    QDir().mkpath(documents);
    // An example opened from its folder: Save As offers the documents folder, the example's name.
    REQUIRE(h.files.openFile(kTwoKeyframes));
    CHECK(h.files.saveSuggestion() == QDir(documents).filePath(QFileInfo(kTwoKeyframes).fileName()));
    // Once a project is saved somewhere, Save As starts there, for this project and a new one.
    QDir(dir.path()).mkpath("mine");
    REQUIRE(h.files.saveTo(dir.filePath("mine/walk.linea")));
    CHECK(h.files.saveSuggestion() == QDir(dir.filePath("mine")).filePath("walk.linea"));
    REQUIRE(h.files.openFile(kTwoKeyframes));
    CHECK(h.files.saveSuggestion() == QDir(dir.filePath("mine")).filePath(QFileInfo(kTwoKeyframes).fileName()));
    REQUIRE(h.files.newProject());
    CHECK(QFileInfo(h.files.saveSuggestion()).absolutePath() == QFileInfo(dir.filePath("mine")).absoluteFilePath());
}

TEST_CASE("File > Close (Ctrl+W) closes the project after asking, leaving a new one", "[files]")
{
    QTemporaryDir dir;
    Harness h(dir.filePath("settings.ini"));
    REQUIRE(h.files.openFile(kTwoKeyframes));
    editProject(h.document);
    h.answer = FileController::SaveChoice::Cancel;
    CHECK_FALSE(h.files.closeProject());
    CHECK(h.document.filePath() == QFileInfo(kTwoKeyframes).absoluteFilePath());
    h.answer = FileController::SaveChoice::Discard;
    CHECK(h.files.closeProject());
    CHECK(h.prompts == 2);
    CHECK(h.document.filePath().isEmpty());
    CHECK(h.document.project().keyframes.empty());
}

TEST_CASE("autosave writes the recovery file and never touches the user's file", "[files]")
{
    QTemporaryDir dir;
    Harness h(dir.filePath("settings.ini"));
    const QString userFile = dir.filePath("mine.linea");
    REQUIRE(QFile::copy(kTwoKeyframes, userFile));
    REQUIRE(h.files.openFile(userFile));
    const QByteArray userBytes = readAll(userFile);
    const QDateTime userTime = QFileInfo(userFile).lastModified();

    Autosave autosave(&h.document, dir.filePath("recovery"));
    REQUIRE(autosave.writeNow()); // nothing changed yet: nothing written
    REQUIRE_FALSE(QFileInfo::exists(autosave.recoveryFile()));

    editProject(h.document);
    REQUIRE(autosave.writeNow());
    REQUIRE(QFileInfo::exists(autosave.recoveryFile()));
    auto recovered = loadProject(autosave.recoveryFile().toStdString());
    REQUIRE(recovered);
    REQUIRE(serializeProject(*recovered) == serializeProject(h.document.project()));
    REQUIRE(readAll(userFile) == userBytes);
    REQUIRE(QFileInfo(userFile).lastModified() == userTime);

    REQUIRE(h.files.save()); // saved: nothing left to recover
    REQUIRE_FALSE(QFileInfo::exists(autosave.recoveryFile()));
    autosave.finish();
}

TEST_CASE("after a crash the autosaved work is offered and recovered as modified", "[files]")
{
    QTemporaryDir dir;
    const QString recoveryDir = dir.filePath("recovery");
    const QString userFile = dir.filePath("mine.linea");
    REQUIRE(QFile::copy(kTwoKeyframes, userFile));
    std::string crashed;
    {
        Harness session(dir.filePath("settings.ini"));
        REQUIRE(session.files.openFile(userFile));
        Autosave autosave(&session.document, recoveryDir);
        editProject(session.document);
        REQUIRE(autosave.writeNow());
        crashed = serializeProject(session.document.project());
        REQUIRE_FALSE(findRecovery(recoveryDir)); // a live session's file is never offered
    } // gone without finish(): the recovery file stays, as after a crash

    Harness next(dir.filePath("settings2.ini"));
    int offered = 0;
    QString offeredOriginal;
    REQUIRE(offerRecovery(next.files, recoveryDir, [&](const RecoveryCandidate &candidate) {
        ++offered;
        offeredOriginal = candidate.originalPath;
        return true;
    }));
    REQUIRE(offered == 1);
    REQUIRE(offeredOriginal == userFile);
    REQUIRE(serializeProject(next.document.project()) == crashed);
    REQUIRE(next.document.filePath() == userFile);
    REQUIRE_FALSE(next.document.undoStack()->isClean());
    REQUIRE_FALSE(findRecovery(recoveryDir)); // offered once only
    REQUIRE(next.errors.isEmpty());
}

TEST_CASE("discarding the recovery removes it and a clean exit leaves none", "[files]")
{
    QTemporaryDir dir;
    const QString recoveryDir = dir.filePath("recovery");
    {
        Harness session(dir.filePath("settings.ini"));
        REQUIRE(session.files.openFile(kTwoKeyframes));
        Autosave autosave(&session.document, recoveryDir);
        editProject(session.document);
        REQUIRE(autosave.writeNow());
    }
    Harness next(dir.filePath("settings2.ini"));
    REQUIRE_FALSE(offerRecovery(next.files, recoveryDir, [](const RecoveryCandidate &) { return false; }));
    REQUIRE_FALSE(findRecovery(recoveryDir));
    REQUIRE(next.document.project().keyframes.empty());

    Autosave clean(&next.document, recoveryDir);
    editProject(next.document);
    REQUIRE(clean.writeNow());
    REQUIRE(QFileInfo::exists(clean.recoveryFile()));
    clean.finish();
    REQUIRE_FALSE(QFileInfo::exists(clean.recoveryFile()));
    REQUIRE_FALSE(findRecovery(recoveryDir));
}

TEST_CASE("settings keep typed values and their defaults", "[files]")
{
    QTemporaryDir dir;
    Settings settings(dir.filePath("settings.ini"));
    REQUIRE(settings.autosaveSeconds() == 60);
    REQUIRE(settings.language() == Language::System);
    REQUIRE_FALSE(settings.onionEnabled());
    REQUIRE(settings.onionBefore() == 1);
    REQUIRE(settings.onionAfter() == 1);
    REQUIRE(settings.onionOpacity() == Approx(0.35));
    settings.setLanguage(Language::French);
    settings.setAutosaveSeconds(15);
    for (int i = 0; i < 12; ++i)
        settings.addRecentFile(dir.filePath(QString("p%1.linea").arg(i)));
    settings.addRecentFile(dir.filePath("p3.linea"));

    Settings again(dir.filePath("settings.ini"));
    REQUIRE(again.language() == Language::French);
    REQUIRE(again.autosaveSeconds() == 15);
    REQUIRE(again.recentFiles().size() == Settings::kMaxRecentFiles);
    REQUIRE(again.recentFiles().constFirst() == dir.filePath("p3.linea"));
    REQUIRE(again.recentFiles().count(dir.filePath("p3.linea")) == 1);
}

TEST_CASE("a file dialog starts in a folder that exists, even when the remembered one is gone", "[files]")
{
    QTemporaryDir dir;
    Settings settings(dir.filePath("settings.ini"));
    CHECK(QFileInfo(settings.lastFolder("character")).isDir()); // no ~/Documents on this machine
    QDir(dir.path()).mkdir("rigs");
    settings.setLastFolder("character", dir.filePath("rigs"));
    CHECK(settings.lastFolder("character") == dir.filePath("rigs"));
    QDir(dir.path()).rmdir("rigs");
    const QString fallback = settings.lastFolder("character");
    CHECK(fallback != dir.filePath("rigs"));
    CHECK(QFileInfo(fallback).isDir());
}

TEST_CASE("the example project opens with keyframes posed by their strokes", "[files]")
{
    QTemporaryDir dir;
    Harness h(dir.filePath("settings.ini"));
    REQUIRE(h.files.openFile(QStringLiteral(LINEA_SOURCE_DIR "/resources/examples/jump.linea")));
    const Project &project = h.document.project();
    REQUIRE(project.keyframes.size() >= 4);
    for (const Keyframe &key : project.keyframes) {
        REQUIRE_FALSE(key.strokes.empty());
        REQUIRE(key.pose);
        REQUIRE(key.interpolation == Interpolation::Smooth);
    }
    // The stored poses are what replaying the strokes gives: the example was made with strokes.
    // Loose tolerances (|q·q'| within 2 % of 1, 1 cm): solver tuning moves poses a little; re-solve
    // the example (resources/examples/make_jump.py) when the solver changes.
    Project replayed = project;
    REQUIRE(solveKeyframes(replayed, *h.document.character()));
    for (size_t i = 0; i < project.keyframes.size(); ++i) {
        CAPTURE(i);
        REQUIRE((replayed.keyframes[i].pose->root - project.keyframes[i].pose->root).norm() < 1e-2);
        for (const auto &[joint, q] : project.keyframes[i].pose->rotations)
            REQUIRE(std::abs(std::abs(q.dot(replayed.keyframes[i].pose->rotations.at(joint))) - 1) < 2e-2);
    }
}
