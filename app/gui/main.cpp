// linea: the desktop app. Parses the command line, loads the character, shows the main window.
#include "mainwindow.h"

#include "character/character.h"
#include "document.h"
#include "framebench.h"
#include "glformat.h"
#include "sketchcanvas.h"

#include <QApplication>
#include <QCommandLineParser>

#include <cstdio>
#include <cstring>

namespace {

// Hidden --bench-frames N: renders N frames of the mannequin at 1600x1000, prints median times.
int runFrameBench(linea::Document &document, int frames)
{
    linea::SketchCanvas canvas(&document);
    canvas.resize(1600, 1000);
    canvas.show();
    if (!linea::waitForExposed(canvas))
        return 1;
    canvas.repaint(); // first frame compiles shaders and uploads the mesh
    const linea::FrameBenchResult r = linea::benchFrames(canvas, frames);
    std::printf("frames %d at 1600x1000: median paint %.2f ms (GL to glFinish), median frame %.2f ms\n",
                r.frames, r.medianPaintMs, r.medianFrameMs);
    return 0;
}

void addOptions(QCommandLineParser &parser, QCommandLineOption &bench)
{
    parser.setApplicationDescription(
        QCoreApplication::translate("main", "Pose characters by sketching lines of action."));
    parser.addHelpOption();
    parser.addVersionOption();
    bench.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(bench);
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
    if (wantsInfoOnly(argc, argv)) { // --help and --version need no display
        QCoreApplication app(argc, argv);
        QCoreApplication::setApplicationVersion(QStringLiteral(LINEA_VERSION));
        addOptions(parser, bench);
        parser.process(app);
        return 0;
    }
    linea::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Linea"));
    QApplication::setApplicationVersion(QStringLiteral(LINEA_VERSION));
    addOptions(parser, bench);
    parser.process(app);

    linea::Document document;
    document.setCharacter(linea::makeMannequin());
    if (parser.isSet(bench))
        return runFrameBench(document, std::max(parser.value(bench).toInt(), 1));

    linea::MainWindow window(&document);
    window.show();
    return app.exec();
}
