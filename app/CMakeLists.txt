# Thin executables: linea-cli (headless) and linea (the GUI).
add_executable(linea-cli
  cli/main.cpp cli/args.cpp cli/args.h cli/commands.h cli/bench.h
  cli/chainscommand.cpp cli/infocommand.cpp cli/solvecommand.cpp cli/exportcommand.cpp
  cli/benchcommand.cpp cli/benchsolver.cpp cli/benchanim.cpp cli/benchproject.cpp)
target_include_directories(linea-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(linea-cli PRIVATE linea_core nlohmann_json::nlohmann_json)
target_compile_options(linea-cli PRIVATE -Wall -Wextra)

if(LINEA_BUILD_GUI)
  # The main window's wiring and the translations, in a library so the GUI tests drive the real window.
  file(GLOB LINEA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.h)
  list(REMOVE_ITEM LINEA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gui/main.cpp)
  qt_add_library(linea_app STATIC ${LINEA_APP_SOURCES})
  target_include_directories(linea_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  target_link_libraries(linea_app PUBLIC linea_widgets)
  target_compile_options(linea_app PRIVATE -Wall -Wextra)

  # translations/linea_fr.ts: `cmake --build B --target update_translations` rescans app/ and
  # widgets/ (lupdate); the compiled .qm is embedded as :/i18n/linea_fr.qm.
  file(GLOB_RECURSE LINEA_TR_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.h
    ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h)
  qt_add_translations(linea_app
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/linea_fr.ts
    SOURCES ${LINEA_TR_SOURCES}
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/widgets ${CMAKE_CURRENT_SOURCE_DIR}/gui
    LUPDATE_OPTIONS -no-obsolete -locations none)

  qt_add_executable(linea gui/main.cpp)
  target_link_libraries(linea PRIVATE linea_app)
  target_compile_definitions(linea PRIVATE LINEA_VERSION="${PROJECT_VERSION}")
  target_compile_options(linea PRIVATE -Wall -Wextra)
endif()
