// The test programs live in build/tests, linea-import in build/app: name it for them, as
// LINEA_IMPORT would for any program that is not installed beside it (core/character/importprocess.h).
// A LINEA_IMPORT already set (a test of a missing program, a developer's own) is kept.
#include <cstdlib>

namespace {
const bool kImportProgramNamed = [] {
    ::setenv("LINEA_IMPORT", LINEA_IMPORT_EXE, 0);
    return true;
}();
} // namespace
