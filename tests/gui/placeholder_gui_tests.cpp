// PLACEHOLDER until the GUI tests land (they bring their own QApplication main).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
