// The GUI tests' runner: a QApplication with the app's GL format, then Catch2.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "gl/glformat.h"

#include <QApplication>
#include <QtGlobal>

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

// With no session bus (Xvfb in CI), Qt's D-Bus calls make libdbus "autolaunch" one: it fork()s
// this multi-threaded process, and the child mallocs before its exec. Under ASan that child can
// find the allocator's lock held by a thread that no longer exists, and hang for ever (a
// sanitized CI run did, in files_tests). A bus address that cannot connect stops the autolaunch;
// the children the tests start (linea, linea-import) inherit it.
void keepDBusFromAutolaunching()
{
    if (!qEnvironmentVariableIsSet("DBUS_SESSION_BUS_ADDRESS"))
        qputenv("DBUS_SESSION_BUS_ADDRESS", "unix:path=/nonexistent/linea-tests-have-no-session-bus");
}
} // namespace

int main(int argc, char **argv)
{
    if (onlyListing(argc, argv))
        return Catch::Session().run(argc, argv);
    keepDBusFromAutolaunching();
    linea::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    return Catch::Session().run(argc, argv);
}
