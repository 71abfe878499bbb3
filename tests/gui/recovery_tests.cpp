// Crash recovery keeps every project's work to itself (issue 16): a session is killed mid-edit
// on a/x.linea and another on b/x.linea (same name, other folder); opening b offers b's work
// only, with its full path and time, and Save writes b alone; a's work waits for a.
#include <catch2/catch.hpp>

#include "document.h"
#include "files/autosave.h"
#include "files/filecontroller.h"
#include "files/recovery.h"
#include "project/projectio.h"
#include "settings.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLocale>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QUndoStack>

#include <cstdio>

using namespace linea;

namespace {

const QString kTwoKeyframes = QStringLiteral(LINEA_TEST_DATA_DIR "/two_keyframes.linea");
const char *kChildTest = "[.recovery_child]"; // by tag: Catch splits test names at commas

QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

struct Session {
    Document document;
    Settings settings;
    FileController files;
    QStringList errors;
    explicit Session(const QString &iniFile) : settings(iniFile), files(&document, &settings, nullptr)
    {
        files.setErrorReporter([this](const QString &message) { errors << message; });
        files.setSavePrompt([] { return FileController::SaveChoice::Discard; });
        files.setFileChooser([](bool) { return QString(); }); // Save As: the user cancels
    }
};

bool hasKeyframeAt(const Project &project, int frame)
{
    for (const Keyframe &k : project.keyframes)
        if (k.frame == frame)
            return true;
    return false;
}

/**
 * Runs this test program again as a Linea session editing `project` (a keyframe added at
 * `frame`, then autosaved to `recoveryDir`), and kills it with SIGKILL once it has autosaved.
 */
void crashSession(const QString &project, int frame, const QString &recoveryDir, const QString &scratch)
{
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("LINEA_TEST_PROJECT"), project);
    env.insert(QStringLiteral("LINEA_TEST_FRAME"), QString::number(frame));
    env.insert(QStringLiteral("LINEA_TEST_RECOVERY_DIR"), recoveryDir);
    env.insert(QStringLiteral("LINEA_TEST_SETTINGS"), scratch + QStringLiteral("/child-%1.ini").arg(frame));
    child.setProcessEnvironment(env);
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QCoreApplication::applicationFilePath(), {QString::fromLatin1(kChildTest)});
    REQUIRE(child.waitForStarted(30000));
    QByteArray out;
    QElapsedTimer clock;
    clock.start();
    while (!out.contains("autosaved") && child.state() == QProcess::Running && clock.elapsed() < 120000)
        if (child.waitForReadyRead(1000))
            out += child.readAllStandardOutput();
    INFO(out.toStdString());
    REQUIRE(out.contains("autosaved"));
    child.kill(); // SIGKILL: no clean exit, no finish(), as in a crash
    REQUIRE(child.waitForFinished(30000));
    CHECK(child.exitStatus() == QProcess::CrashExit);
}

} // namespace

// Not a test of its own (hidden): the session crashSession starts and kills.
TEST_CASE("recovery child: open a project, edit it, autosave, wait to be killed", "[.recovery_child]")
{
    const QString project = qEnvironmentVariable("LINEA_TEST_PROJECT");
    REQUIRE_FALSE(project.isEmpty());
    Session session(qEnvironmentVariable("LINEA_TEST_SETTINGS"));
    REQUIRE(session.files.openFile(project));
    Autosave autosave(&session.document, qEnvironmentVariable("LINEA_TEST_RECOVERY_DIR"));
    REQUIRE(session.document.addKeyframe(qEnvironmentVariable("LINEA_TEST_FRAME").toInt()).isEmpty());
    REQUIRE(autosave.writeNow());
    std::fputs("autosaved\n", stdout);
    std::fflush(stdout);
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < 300000) { // mid-edit until killed (or five minutes)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
        QThread::msleep(20);
    }
    FAIL("not killed");
}

TEST_CASE("two projects of the same name in different folders recover each into its own file only",
          "[files][recovery]")
{
    QTemporaryDir dir;
    REQUIRE(QDir(dir.path()).mkpath(QStringLiteral("a")));
    REQUIRE(QDir(dir.path()).mkpath(QStringLiteral("b")));
    const QString a = dir.filePath(QStringLiteral("a/x.linea")), b = dir.filePath(QStringLiteral("b/x.linea"));
    REQUIRE(QFile::copy(kTwoKeyframes, a));
    REQUIRE(QFile::copy(kTwoKeyframes, b));
    const QString recoveryDir = dir.filePath(QStringLiteral("recovery"));
    crashSession(a, 30, recoveryDir, dir.path());
    crashSession(b, 40, recoveryDir, dir.path());
    const QByteArray aBytes = readAll(a), bBytes = readAll(b);

    // Opening b: b's work is offered, named by its whole path, with the time it was autosaved.
    Session next(dir.filePath(QStringLiteral("next.ini")));
    QString question;
    RecoveryCandidate offered;
    REQUIRE(offerRecovery(
        next.files, recoveryDir,
        [&](const RecoveryCandidate &c) {
            offered = c;
            question = recoveryQuestion(c);
            return true;
        },
        b));
    CHECK(offered.originalPath == b);
    CHECK(question.contains(QDir::toNativeSeparators(b)));
    CHECK(question.contains(QLocale().toString(offered.saved, QLocale::ShortFormat)));
    CHECK(hasKeyframeAt(next.document.project(), 40));
    CHECK_FALSE(hasKeyframeAt(next.document.project(), 30));
    CHECK(next.document.filePath() == b);
    CHECK_FALSE(next.document.undoStack()->isClean());
    // Recovering wrote nothing; Save writes b, the file it came from, and nothing else.
    CHECK(readAll(a) == aBytes);
    CHECK(readAll(b) == bBytes);
    REQUIRE(next.files.save());
    CHECK(readAll(a) == aBytes);
    const auto savedB = loadProject(b.toStdString());
    REQUIRE(savedB.ok());
    CHECK(hasKeyframeAt(*savedB, 40));
    CHECK(next.errors.isEmpty());

    // a's work is still there, for a alone.
    CHECK_FALSE(findRecoveryFor(recoveryDir, b));
    const auto forA = findRecoveryFor(recoveryDir, a);
    REQUIRE(forA);
    CHECK(forA->originalPath == a);
    Session later(dir.filePath(QStringLiteral("later.ini")));
    REQUIRE(offerRecovery(later.files, recoveryDir, [](const RecoveryCandidate &) { return true; }, a));
    CHECK(hasKeyframeAt(later.document.project(), 30));
    CHECK_FALSE(hasKeyframeAt(later.document.project(), 40));
    CHECK(later.document.filePath() == a);
    CHECK_FALSE(findRecovery(recoveryDir));
}

TEST_CASE("an untitled project recovers untitled, and Save asks where", "[files][recovery]")
{
    QTemporaryDir dir;
    const QString recoveryDir = dir.filePath(QStringLiteral("recovery"));
    QString id;
    {
        Session crashed(dir.filePath(QStringLiteral("s.ini")));
        REQUIRE(crashed.files.newProject());
        Autosave autosave(&crashed.document, recoveryDir);
        REQUIRE_FALSE(autosave.untitledId().isEmpty());
        REQUIRE(crashed.document.addKeyframe(12).isEmpty());
        REQUIRE(autosave.writeNow());
        id = autosave.untitledId();
        // A new untitled project is another one: another id.
        REQUIRE(crashed.files.newProject());
        CHECK(autosave.untitledId() != id);
        REQUIRE(crashed.document.addKeyframe(14).isEmpty());
        REQUIRE(autosave.writeNow());
        id = autosave.untitledId();
    } // gone without finish()
    const auto candidate = findRecovery(recoveryDir);
    REQUIRE(candidate);
    CHECK(candidate->originalPath.isEmpty());
    CHECK(candidate->untitledId == id);
    CHECK(recoveryQuestion(*candidate).contains(QStringLiteral("an untitled project")));
    CHECK_FALSE(findRecoveryFor(recoveryDir, dir.filePath(QStringLiteral("x.linea"))));

    Session next(dir.filePath(QStringLiteral("n.ini")));
    REQUIRE(offerRecovery(next.files, recoveryDir, [](const RecoveryCandidate &) { return true; }));
    CHECK(hasKeyframeAt(next.document.project(), 14));
    CHECK_FALSE(hasKeyframeAt(next.document.project(), 12)); // the first project's work went with it
    CHECK(next.document.filePath().isEmpty());
    CHECK_FALSE(next.files.save()); // Save As, cancelled: nothing written
    CHECK(QDir(dir.path()).entryList({QStringLiteral("*.linea")}, QDir::Files).isEmpty());
}

TEST_CASE("a recovery record that is damaged or huge ties the work to no file", "[files][recovery][badinput]")
{
    QTemporaryDir dir;
    const QString recoveryDir = dir.filePath(QStringLiteral("recovery"));
    REQUIRE(QDir().mkpath(recoveryDir));
    for (const QByteArray &record : {QByteArray(100000, 'x'), QByteArray("relative/x.linea"), QByteArray("\xff\xfe\0", 3)}) {
        INFO(record.left(20).toStdString());
        const QString file = recoveryDir + QStringLiteral("/recovery-999999.linea");
        REQUIRE(QFile::copy(kTwoKeyframes, file));
        QFile path(recoveryDir + QStringLiteral("/recovery-999999.path"));
        REQUIRE(path.open(QIODevice::WriteOnly));
        path.write(record);
        path.close();
        const auto candidate = findRecovery(recoveryDir);
        REQUIRE(candidate);
        CHECK(candidate->originalPath.isEmpty());
        discardRecovery(*candidate);
        QFile::remove(file);
    }
}
