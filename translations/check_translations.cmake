# CTest check: translations/linea_fr.ts must translate every string in app/gui and widgets/.
# Runs lupdate over the sources into a copy of the .ts; the copy then holds an "unfinished"
# entry for each string the .ts leaves untranslated or does not have yet.
# Usage: cmake -DLUPDATE=... -DSOURCE_DIR=... -DWORK_DIR=... -P check_translations.cmake
file(GLOB_RECURSE sources
  ${SOURCE_DIR}/app/gui/*.cpp ${SOURCE_DIR}/app/gui/*.h
  ${SOURCE_DIR}/widgets/*.cpp ${SOURCE_DIR}/widgets/*.h)
file(MAKE_DIRECTORY ${WORK_DIR})
set(copy ${WORK_DIR}/linea_fr.ts)
file(COPY_FILE ${SOURCE_DIR}/translations/linea_fr.ts ${copy})
string(REPLACE ";" "\n" list "${sources}")
file(WRITE ${WORK_DIR}/sources.lst "${list}\n")
# The include paths of the update_translations target (app/CMakeLists.txt): without them lupdate
# cannot see that a class is in namespace linea, and files its strings under "TimelinePanel"
# where tr() at run time looks them up under "linea::TimelinePanel" (French timeline was English).
execute_process(COMMAND ${LUPDATE} -no-obsolete -locations none -I ${SOURCE_DIR}/widgets -I ${SOURCE_DIR}/app/gui
          @${WORK_DIR}/sources.lst -ts ${copy}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lupdate failed (${rc}):\n${out}${err}")
endif()
file(READ ${copy} ts)
string(REGEX MATCHALL "<message>[^<]*<source>[^<]*</source>[^<]*(<comment>[^<]*</comment>[^<]*)?<translation type=\"unfinished\"" bad "${ts}")
list(LENGTH bad count)
if(count GREATER 0)
  foreach(entry IN LISTS bad)
    string(REGEX REPLACE ".*<source>([^<]*)</source>.*" "\\1" text "${entry}")
    message(STATUS "untranslated: ${text}")
  endforeach()
  message(FATAL_ERROR "${count} string(s) untranslated in translations/linea_fr.ts; run the "
    "update_translations target and translate them (Qt Linguist, or edit the .ts)")
endif()
message(STATUS "linea_fr.ts translates every string of app/gui and widgets/")
