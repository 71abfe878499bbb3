# linea_core: the GUI-free library. Sub-folders by concern; see each folder's README line in its headers.
file(GLOB_RECURSE LINEA_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(linea_core STATIC ${LINEA_CORE_SOURCES})
target_include_directories(linea_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(linea_core PUBLIC Eigen3::Eigen PRIVATE assimp::assimp nlohmann_json::nlohmann_json)
target_compile_options(linea_core PRIVATE -Wall -Wextra)
# Eigen's fixed-size types are used by value in std::vector; C++17 aligned new makes that safe.
target_compile_definitions(linea_core PUBLIC EIGEN_MPL2_ONLY)
