// linea: the desktop app. Parses the command line, loads the character, shows the main window.
#include "mainwindow.h"

#include "language.h"
#include "settings.h"

#include "character/character.h"
#include "document.h"
#include "files/filecontroller.h"
#include "files/projectfile.h"
#include "canvas/framebench.h"
#include "gl/glformat.h"
#include "playbackbench.h"
#include "canvas/sketchcanvas.h"

#include <QApplication>
#include <QCommandLineParser>

#include <cstdio>
#include <cstring>

namespace {

// Hidden --bench-frames N: renders N frames of the mannequin at 1600x1000, prints median times,
// then plays and scrubs it and prints the rates (figures to report; no test asserts them).
int runFrameBench(linea::Document &document, int frames)
{
    linea::SketchCanvas canvas(&document);
    canvas.resize(1600, 1000);
    canvas.show();
    if (!linea::waitForExposed(canvas))
        return 1;
    linea::paintNow(canvas); // the first frame compiles shaders and uploads the mesh
    const linea::FrameBenchResult r = linea::benchFrames(canvas, frames);
    std::printf("frames %d at 1600x1000: median paint %.2f ms (GL to glFinish), median frame %.2f ms (change to presented)\n",
                r.frames, r.medianPaintMs, r.medianFrameMs);
    std::printf("  by pass (medians): character %.2f, backdrop %.2f, antialiasing (%s) %.2f, overlay %.2f ms\n",
                r.sceneMs, r.backdropMs, r.antialiasing, r.antialiasMs, r.overlayMs);
    std::printf("  CPU time of a repaint, all threads: %.2f ms; still (antialiased) frame paint %.2f ms "
                "(antialiasing %.2f)\n",
                r.medianCpuMs, r.medianStillPaintMs, r.stillAntialiasMs);
    std::printf("  scrubbing, camera still: median paint %.2f ms, median step (set frame to painted) %.2f ms\n",
                r.medianScrubPaintMs, r.medianScrubFrameMs);
    std::printf("    by pass (medians): character %.2f, backdrop %.2f, overlay %.2f ms; setCurrentFrame %.2f ms\n",
                r.scrubSceneMs, r.scrubBackdropMs, r.scrubOverlayMs, r.medianScrubChangeMs);
    const linea::PlaybackBenchResult p = linea::benchPlayback(canvas, 2.0);
    std::printf("playback: canvas alone %.1f repaints/s, document sampling %.0f frames/s\n",
                p.canvasRepaintsPerSecond, p.documentSamplesPerSecond);
    std::printf("  playing at %.0f fps for 2 s: %.1f canvas updates/s, %d frames posed, %d shown and %d dropped\n",
                p.fps, p.playUpdatesPerSecond, p.playFramesPosed, p.playShown, p.playDropped);
    std::printf("  scrubbing as fast as it paints: %.1f canvas updates/s\n", p.scrubUpdatesPerSecond);
    return 0;
}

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
        return runFrameBench(document, std::max(parser.value(bench).toInt(), 1));
    }

    linea::MainWindow window(&document);
    window.restoreLayout();
    window.show();
    openStartupFile(window, parser);
    if (parser.isSet(play))
        window.startPlayback();
    return app.exec();
}
