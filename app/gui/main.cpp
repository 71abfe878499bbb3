// linea: the desktop app. Parses the command line, loads the character, shows the main window.
#include "mainwindow.h"

#include "benchframes.h"

#include "language.h"
#include "settings.h"

#include "character/character.h"
#include "document.h"
#include "files/filecontroller.h"
#include "files/projectfile.h"
#include "gl/glformat.h"

#include <QApplication>
#include <QCommandLineParser>

#include <cstdio>
#include <cstring>

namespace {

void addOptions(QCommandLineParser &parser, QCommandLineOption &bench, const QCommandLineOption &play)
{
    parser.setApplicationDescription(
        QCoreApplication::translate("main", "Pose characters by sketching lines of action."));
    parser.addHelpOption();
    parser.addVersionOption();
    bench.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(bench);
    parser.addOption(play);
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QCoreApplication::translate("main", "A .linea project to open."),
                                 QStringLiteral("[FILE.linea]"));
}

/**
 * Opens the project named on the command line, unless the user recovers a crashed session's work
 * on that very file; with no file named, offers the newest crashed session's work.
 */
void openStartupFile(linea::MainWindow &window, const QCommandLineParser &parser)
{
    if (parser.positionalArguments().isEmpty()) {
        window.offerRecovery();
        return;
    }
    const QString path = parser.positionalArguments().constFirst();
    if (!window.offerRecovery(path))
        window.files()->openFile(path);
}

/**
 * Where the window system sends no frame callbacks (X11 without a compositor's frame sync),
 * QWindow::requestUpdate(), which schedules every canvas frame, first waits
 * QT_QPA_UPDATE_IDLE_TIME, 5 ms by default: a third of a whole frame at 1600x1000 on llvmpipe
 * (README, Speed). Input is still read between frames. A value the user set stays.
 */
void presentFramesWithoutIdleWait()
{
    if (!qEnvironmentVariableIsSet("QT_QPA_UPDATE_IDLE_TIME"))
        qputenv("QT_QPA_UPDATE_IDLE_TIME", "0");
}

bool wantsInfoOnly(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        for (const char *flag : {"-h", "--help", "--help-all", "-v", "--version"})
            if (std::strcmp(argv[i], flag) == 0)
                return true;
    return false;
}

} // namespace

int main(int argc, char **argv)
{
    QCommandLineParser parser;
    QCommandLineOption bench(QStringLiteral("bench-frames"), QStringLiteral("benchmark N frames"),
                             QStringLiteral("N"));
    QCommandLineOption play(QStringLiteral("play"), QStringLiteral("start playing the animation once open"));
    if (wantsInfoOnly(argc, argv)) { // --help and --version need no display
        QCoreApplication app(argc, argv);
        QCoreApplication::setApplicationVersion(QStringLiteral(LINEA_VERSION));
        addOptions(parser, bench, play);
        parser.process(app);
        return 0;
    }
    linea::setDefaultSurfaceFormat();
    presentFramesWithoutIdleWait();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Linea"));
    QApplication::setApplicationName(QStringLiteral("Linea"));
    QApplication::setApplicationVersion(QStringLiteral(LINEA_VERSION));
    linea::Translations translations;
    translations.install(linea::localeFor(linea::Settings().language()));
    addOptions(parser, bench, play);
    parser.process(app);

    linea::Document document;
    document.setCharacter(linea::makeMannequin());
    if (parser.isSet(bench)) {
        if (!parser.positionalArguments().isEmpty()) { // a project to scrub through
            auto loaded = linea::readProjectFile(parser.positionalArguments().first());
            if (!loaded) {
                std::fprintf(stderr, "error: %s\n", loaded.error().message.c_str());
                return 2;
            }
            document.resetProject(std::move(loaded->project), std::move(loaded->character),
                                  parser.positionalArguments().first());
        }
        return linea::runFrameBench(document, std::max(parser.value(bench).toInt(), 1));
    }

    linea::MainWindow window(&document);
    window.restoreLayout();
    window.show();
    openStartupFile(window, parser);
    if (parser.isSet(play))
        window.startPlayback();
    return app.exec();
}
