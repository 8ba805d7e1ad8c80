# libgrasp: the method (planner, prototypes, KLR, tactile predictor, adapter, statistics).
# Eigen and a header-only JSON library only; never Bullet or OSMesa.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

file(GLOB_RECURSE _grasp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(grasp ${_grasp_sources})
add_library(grasp::grasp ALIAS grasp)
target_include_directories(grasp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(grasp PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_features(grasp PUBLIC cxx_std_20)
grasp_set_warnings(grasp)
