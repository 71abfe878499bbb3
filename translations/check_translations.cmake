# CTest check: translations/linea_fr.ts must translate every string in app/gui and widgets/, and
# translations/linea_en.ts must give every plural string ("%n keyframe(s)") its English forms.
# Runs lupdate over the sources into copies of the .ts files; a copy then holds an "unfinished"
# entry for each string the .ts leaves untranslated or does not have yet.
# Usage: cmake -DLUPDATE=... -DSOURCE_DIR=... -DWORK_DIR=... -P check_translations.cmake
file(GLOB_RECURSE sources
  ${SOURCE_DIR}/app/gui/*.cpp ${SOURCE_DIR}/app/gui/*.h
  ${SOURCE_DIR}/widgets/*.cpp ${SOURCE_DIR}/widgets/*.h)
file(MAKE_DIRECTORY ${WORK_DIR})
string(REPLACE ";" "\n" list "${sources}")
file(WRITE ${WORK_DIR}/sources.lst "${list}\n")
function(find_unfinished ts_source options out_count)
  get_filename_component(name ${ts_source} NAME)
  set(copy ${WORK_DIR}/${name})
  file(COPY_FILE ${ts_source} ${copy})
  execute_process(COMMAND ${LUPDATE} ${options} -no-obsolete -locations none -I ${SOURCE_DIR}/widgets
            -I ${SOURCE_DIR}/app/gui @${WORK_DIR}/sources.lst -ts ${copy}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "lupdate failed (${rc}):\n${out}${err}")
  endif()
  file(READ ${copy} ts)
  # Plain and plural (numerus="yes") messages alike.
  string(REGEX MATCHALL "<message( numerus=\"yes\")?>[^<]*<source>[^<]*</source>[^<]*(<comment>[^<]*</comment>[^<]*)?<translation type=\"unfinished\"" bad "${ts}")
  list(LENGTH bad count)
  foreach(entry IN LISTS bad)
    string(REGEX REPLACE ".*<source>([^<]*)</source>.*" "\\1" text "${entry}")
    message(STATUS "${name}: untranslated: ${text}")
  endforeach()
  set(${out_count} ${count} PARENT_SCOPE)
endfunction()

# The include paths of the update_translations target (app/CMakeLists.txt): without them lupdate
# cannot see that a class is in namespace linea, and files its strings under "TimelinePanel"
# where tr() at run time looks them up under "linea::TimelinePanel" (French timeline was English).
find_unfinished(${SOURCE_DIR}/translations/linea_fr.ts "" french)
find_unfinished(${SOURCE_DIR}/translations/linea_en.ts "-pluralonly" english)
if(french GREATER 0 OR english GREATER 0)
  message(FATAL_ERROR "${french} string(s) untranslated in translations/linea_fr.ts, ${english} plural "
    "string(s) without English forms in translations/linea_en.ts; run the update_translations "
    "target and translate them (Qt Linguist, or edit the .ts)")
endif()
message(STATUS "linea_fr.ts translates every string of app/gui and widgets/; linea_en.ts has every plural")
