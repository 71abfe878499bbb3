# Thin executables: linea-cli (headless) and linea (the GUI).
add_executable(linea-cli
  cli/main.cpp cli/args.cpp cli/args.h cli/commands.h cli/bench.h
  cli/chainscommand.cpp cli/infocommand.cpp cli/solvecommand.cpp cli/exportcommand.cpp
  cli/benchcommand.cpp cli/benchsolver.cpp cli/benchanim.cpp)
target_include_directories(linea-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(linea-cli PRIVATE linea_core nlohmann_json::nlohmann_json)
target_compile_options(linea-cli PRIVATE -Wall -Wextra)

if(LINEA_BUILD_GUI)
  qt_add_executable(linea gui/main.cpp gui/mainwindow.cpp gui/mainwindow.h)
  target_link_libraries(linea PRIVATE linea_widgets)
  target_compile_definitions(linea PRIVATE LINEA_VERSION="${PROJECT_VERSION}")
  target_compile_options(linea PRIVATE -Wall -Wextra)
endif()
