# linea_widgets: the Qt widgets (GL canvas, panels, document and undo commands) over linea_core.
file(GLOB LINEA_WIDGETS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.h)
qt_add_library(linea_widgets STATIC ${LINEA_WIDGETS_SOURCES})
target_include_directories(linea_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(linea_widgets PUBLIC linea_core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
target_compile_options(linea_widgets PRIVATE -Wall -Wextra)
