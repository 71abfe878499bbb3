# Thin executables: linea-cli (headless), linea (the GUI) and linea-import (reads a rig file
# with Assimp for both, in its own process: core/character/importprocess.h). linea-import must sit
# beside the other two, so every target that imports depends on it.
add_executable(linea-import import/main.cpp)
target_link_libraries(linea-import PRIVATE linea_core)
target_compile_options(linea-import PRIVATE -Wall -Wextra)

add_executable(linea-cli
  cli/main.cpp cli/args.cpp cli/args.h cli/commands.h cli/bench.h
  cli/chainscommand.cpp cli/infocommand.cpp cli/solvecommand.cpp cli/exportcommand.cpp cli/checkcommand.cpp
  cli/benchcommand.cpp cli/benchsolver.cpp cli/benchaccuracy.cpp cli/benchrigs.cpp cli/benchanim.cpp cli/benchproject.cpp
  cli/benchmotion.cpp)
target_include_directories(linea-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(linea-cli PRIVATE linea_core nlohmann_json::nlohmann_json)
target_compile_options(linea-cli PRIVATE -Wall -Wextra)
# The examples `bench --only motion` measures when LINEA_EXAMPLES_DIR does not name a folder.
target_compile_definitions(linea-cli PRIVATE LINEA_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
add_dependencies(linea-cli linea-import)

if(LINEA_BUILD_GUI)
  # The main window's wiring and the translations, in a library so the GUI tests drive the real window.
  file(GLOB LINEA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.h)
  list(REMOVE_ITEM LINEA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gui/main.cpp)
  qt_add_library(linea_app STATIC ${LINEA_APP_SOURCES})
  target_include_directories(linea_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  target_link_libraries(linea_app PUBLIC linea_widgets)
  target_compile_options(linea_app PRIVATE -Wall -Wextra)
  # Help > Documentation opens README.md from here when no installed copy is found.
  target_compile_definitions(linea_app PRIVATE LINEA_DOC_DIR="${PROJECT_SOURCE_DIR}"
    LINEA_APP_VERSION="${PROJECT_VERSION}")

  # translations/linea_fr.ts: `cmake --build B --target update_translations` rescans app/ and
  # widgets/ (lupdate); linea_en.ts holds only the English plural forms ("Move %n keyframe(s)" ->
  # "Move 1 keyframe" / "Move 2 keyframes", lupdate -pluralonly). Both compiled .qm files are
  # embedded as :/i18n/linea_<lang>.qm.
  file(GLOB_RECURSE LINEA_TR_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.h
    ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h)
  set(LINEA_TS_FR ${PROJECT_SOURCE_DIR}/translations/linea_fr.ts)
  set(LINEA_TS_EN ${PROJECT_SOURCE_DIR}/translations/linea_en.ts)
  set(LINEA_TR_INCLUDES ${PROJECT_SOURCE_DIR}/widgets ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  qt_add_lupdate(linea_app TS_FILES ${LINEA_TS_FR} SOURCES ${LINEA_TR_SOURCES}
    INCLUDE_DIRECTORIES ${LINEA_TR_INCLUDES} OPTIONS -no-obsolete -locations none)
  string(REPLACE ";" "\n" LINEA_TR_SOURCE_LIST "${LINEA_TR_SOURCES}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/linea_tr_sources.lst "${LINEA_TR_SOURCE_LIST}\n")
  add_custom_target(linea_app_lupdate_plurals
    COMMAND Qt6::lupdate -pluralonly -no-obsolete -locations none -I ${PROJECT_SOURCE_DIR}/widgets
            -I ${CMAKE_CURRENT_SOURCE_DIR}/gui @${CMAKE_CURRENT_BINARY_DIR}/linea_tr_sources.lst -ts ${LINEA_TS_EN}
    VERBATIM)
  add_dependencies(update_translations linea_app_lupdate_plurals)
  qt_add_lrelease(linea_app TS_FILES ${LINEA_TS_FR} ${LINEA_TS_EN} QM_FILES_OUTPUT_VARIABLE LINEA_QM_FILES)
  qt_add_resources(linea_app linea_app_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
    FILES ${LINEA_QM_FILES})

  qt_add_executable(linea gui/main.cpp)
  target_link_libraries(linea PRIVATE linea_app)
  add_dependencies(linea linea-import)
  target_compile_definitions(linea PRIVATE LINEA_VERSION="${PROJECT_VERSION}")
  target_compile_options(linea PRIVATE -Wall -Wextra)
endif()
