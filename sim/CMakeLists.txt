# grasp::sim: the world. Bullet (double precision), urdfdom, assimp, OSMesa, libpng.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
# Bullet's HACD convex decomposition (libbullet-extras-dev); double-precision build like Bullet.
find_library(GRASP_HACD_LIBRARY NAMES HACD-float64 REQUIRED)

file(GLOB_RECURSE _sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(grasp_sim ${_sim_sources})
add_library(grasp::sim ALIAS grasp_sim)
target_include_directories(grasp_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Private headers (Bullet conversions, the GL context, table readers) sit beside their sources and
# are included as "<area>/<name>.h" from src/. yaml-cpp is public: grasp_sim/common/yaml_map.h,
# the one YAML reader, is also the experiments' one.
target_include_directories(grasp_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(grasp_sim SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(grasp_sim
  PUBLIC grasp::grasp PkgConfig::BULLET yaml-cpp
  PRIVATE PkgConfig::OSMESA assimp::assimp ${urdfdom_LIBRARIES} PNG::PNG Threads::Threads ${GRASP_HACD_LIBRARY})
grasp_set_warnings(grasp_sim)
