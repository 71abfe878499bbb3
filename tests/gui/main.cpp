// The GUI tests' runner: a QApplication with the app's GL format, then Catch2.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "gl/glformat.h"

#include <QApplication>

#include <cstring>

namespace {
// ctest's test discovery lists the tests at build time, where there is no display.
bool onlyListing(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--list", 6) == 0 || !std::strcmp(argv[i], "-l") ||
            !std::strcmp(argv[i], "-t"))
            return true;
    return false;
}
} // namespace

int main(int argc, char **argv)
{
    if (onlyListing(argc, argv))
        return Catch::Session().run(argc, argv);
    linea::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    return Catch::Session().run(argc, argv);
}
