find_package(Catch2 2.13 REQUIRED)
include(Catch)

set(LINEA_ASSIMP_MODELS "/usr/share/assimp/models" CACHE PATH "Debian assimp-testmodels' models/ folder")

function(linea_test_definitions target)
  target_compile_definitions(${target} PRIVATE
    LINEA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    LINEA_ASSIMP_MODELS="${LINEA_ASSIMP_MODELS}"
    LINEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LINEA_IMPORT_EXE="$<TARGET_FILE:linea-import>"
    LINEA_RIGZOO_DIR="${LINEA_RIGZOO_DIR}")
endfunction()

# The rig zoo (issue 26): rigs made by Blender itself, its Rigify human, basic human and animal
# metarigs skinned and exported with its FBX and glTF defaults by tests/blender/make_rigs.py,
# once per ctest run as the fixture rigify_rigs. Tests that read them are tagged [rigify][.]
# (hidden, so catch_discover_tests leaves them out) and run by one test requiring the fixture.
# "Blender" in both names: the sanitizer run leaves Blender's tests out by name (setup.sh).
set(LINEA_RIGZOO_DIR "${CMAKE_BINARY_DIR}/rigzoo")
add_test(NAME "Blender makes the Rigify rigs (rigzoo/)"
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/blender/make_rigs.py
          -DOUT_DIR=${LINEA_RIGZOO_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/blender/make_rigs.cmake)
set_tests_properties("Blender makes the Rigify rigs (rigzoo/)" PROPERTIES FIXTURES_SETUP rigify_rigs)

# catch_discover_tests splits a test name at ';' (a CMake list): "a; b" became the CTest tests
# "a" and " b", each matching no Catch test, so both passed without running anything. Refuse them.
file(GLOB_RECURSE LINEA_ALL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_tests.cpp)
foreach(source IN LISTS LINEA_ALL_TEST_SOURCES)
  file(STRINGS ${source} semicolon_names REGEX "TEST_CASE\\(\"[^\"]*;")
  if(semicolon_names)
    message(FATAL_ERROR "${source}: a TEST_CASE name holds ';', which CTest cannot run (use ','): ${semicolon_names}")
  endif()
endforeach()

# Core unit tests: no window, no Qt.
file(GLOB LINEA_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
# Helpers shared by the test executables (support/): test characters, external readers, the import program.
set(LINEA_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/support/testcharacter.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/importprogram.cpp)
add_executable(core_tests ${LINEA_CORE_TESTS} ${LINEA_TEST_SUPPORT})
add_dependencies(core_tests linea-import)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(core_tests PRIVATE linea_core assimp::assimp nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
linea_test_definitions(core_tests)
catch_discover_tests(core_tests TEST_PREFIX "core: ")
add_test(NAME "core: Rigify rigs made by Blender import as humanoids ([rigify])" COMMAND core_tests "[rigify]")
set_tests_properties("core: Rigify rigs made by Blender import as humanoids ([rigify])"
  PROPERTIES FIXTURES_REQUIRED rigify_rigs)

# Integration tests that drive linea-cli as a user would.
file(GLOB LINEA_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
# importprogram.cpp: tests that load a rig themselves (CMU 01_01.bvh) need linea-import too.
add_executable(cli_tests ${LINEA_CLI_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/support/importprogram.cpp)
add_dependencies(cli_tests linea-import)
target_link_libraries(cli_tests PRIVATE linea_core assimp::assimp nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
linea_test_definitions(cli_tests)
target_compile_definitions(cli_tests PRIVATE LINEA_CLI="$<TARGET_FILE:linea-cli>")
add_dependencies(cli_tests linea-cli)
catch_discover_tests(cli_tests TEST_PREFIX "cli: ")

# GUI tests: need a real X display (xvfb-run); QOpenGLWidget crashes on the offscreen platform.
if(LINEA_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  file(GLOB LINEA_GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
  add_executable(gui_tests ${LINEA_GUI_TESTS} ${LINEA_TEST_SUPPORT})
  add_dependencies(gui_tests linea-import)
  target_include_directories(gui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(gui_tests PRIVATE linea_app linea_widgets Qt6::Test Catch2::Catch2)
  linea_test_definitions(gui_tests)
  # Tests tagged [focus] need the window to hold the X input focus. With no window manager, a
  # window another test process shows takes it (qWaitForWindowActive failed under ctest -j2), so
  # they run as one test, alone.
  # Tests tagged [screen] read back what the X server shows, where another process's window
  # would cover theirs: alone too.
  catch_discover_tests(gui_tests TEST_PREFIX "gui: " TEST_SPEC "~[focus]~[screen]~[.]") # and not the hidden benches
  add_test(NAME "gui: keyboard focus: shortcuts, fields and dialogs ([focus], run alone)" COMMAND gui_tests "[focus]")
  add_test(NAME "gui: what the screen shows ([screen], run alone)" COMMAND gui_tests "[screen]")
  set_tests_properties("gui: keyboard focus: shortcuts, fields and dialogs ([focus], run alone)"
    "gui: what the screen shows ([screen], run alone)" PROPERTIES RUN_SERIAL TRUE)
  # Fails while translations/linea_fr.ts leaves any string of app/gui or widgets/ untranslated.
  add_test(NAME "i18n: linea_fr.ts translates every string"
    COMMAND ${CMAKE_COMMAND} -DLUPDATE=$<TARGET_FILE:Qt6::lupdate> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/tscheck -P ${PROJECT_SOURCE_DIR}/translations/check_translations.cmake)
endif()

# libFuzzer targets, one per loader and the stroke pipeline; seeds in fuzz/corpus/<name>/.
# ./setup.sh fuzz builds and runs them (docs/robustness.md).
if(LINEA_FUZZ)
  foreach(name project bvh import stroke)
    add_executable(fuzz_${name} fuzz/fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE linea_core nlohmann_json::nlohmann_json)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
