# recipes: the SOTP two-stage recipe on top of the framework (the `sotp` command-line tool is
# in apps/).
# (The one-call OCP driver SolveOcp is framework code: sotp::solve, in solvers/driver.)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/paths/CMakeLists.txt)
  add_subdirectory(src/paths)
endif()

file(GLOB SOTP_RECIPE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/sotp/*.cc)
add_library(sotp_recipes ${SOTP_RECIPE_SOURCES})
add_library(sotp::recipes ALIAS sotp_recipes)
set_target_properties(sotp_recipes PROPERTIES EXPORT_NAME recipes)
target_include_directories(sotp_recipes PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sotp_recipes PUBLIC sotp::core sotp::transcription sotp::solvers sotp::solve)
if(TARGET sotp_models)
  target_link_libraries(sotp_recipes PUBLIC sotp::models)
endif()
if(TARGET sotp_recipes_geometry)
  target_link_libraries(sotp_recipes PUBLIC sotp::recipes_geometry)
endif()
sotp_target_defaults(sotp_recipes)

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
