# grasp::sim: the world. Bullet (double precision), urdfdom, assimp, OSMesa, libpng, libjpeg.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# JPEG textures (libjpeg62-turbo-dev: libjpeg-turbo with the libjpeg 6.2 API).
pkg_check_modules(JPEG REQUIRED IMPORTED_TARGET libjpeg)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
# Bullet's HACD convex decomposition (libbullet-extras-dev); double-precision build like Bullet.
find_library(GRASP_HACD_LIBRARY NAMES HACD-float64 REQUIRED)

# grasp_sim_library(NAME SOURCES...): a library of simulator sources with grasp_sim's headers,
# include paths and dependencies.
function(grasp_sim_library name)
  add_library(${name} ${ARGN})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_include_directories(${name} SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(${name}
    PUBLIC grasp::grasp PkgConfig::BULLET yaml-cpp
    PRIVATE PkgConfig::OSMESA assimp::assimp ${urdfdom_LIBRARIES} PNG::PNG PkgConfig::JPEG
            Threads::Threads
            ${GRASP_HACD_LIBRARY})
  grasp_set_warnings(${name})
endfunction()

file(GLOB_RECURSE _sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
grasp_sim_library(grasp_sim ${_sim_sources})
add_library(grasp::sim ALIAS grasp_sim)

if(GRASP_BUILD_FUZZERS)
  # The fuzz build (fuzz/) compiles everything with ASan, UBSan and coverage, about three times
  # as slowly as the normal build; its harnesses reach only these files of the simulator (the
  # parsers, what they call, and the trial-record vocabulary of grasp_executor), so it compiles
  # them alone instead of all of grasp_sim. A harness that comes to need another file fails to
  # link, naming the missing symbol: add the file here.
  set(_fuzz_sim_sources
    common/yaml_map.cc
    hand/hand.cc hand/hand_description.cc hand/joint_space_constraint.cc hand/palm_face_frame.cc
    hand/urdf_hand_loader.cc
    objects/builtin_shapes.cc objects/mass_properties.cc objects/object_set.cc
    objects/off_centre_shapes.cc objects/procedural_objects.cc objects/tsv_table.cc
    objects/ycb_manifest.cc
    render/camera_config.cc render/camera_pose.cc render/depth_camera.cc render/gl_context.cc
    render/gl_draw.cc render/png_io.cc render/primitive_meshes.cc render/renderer.cc
    render/rgb_image.cc render/texture_io.cc
    scene/failure_anatomy.cc
    scene/grasp_executor.cc
    world/world.cc)
  list(TRANSFORM _fuzz_sim_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/)
  grasp_sim_library(grasp_sim_fuzz ${_fuzz_sim_sources})
endif()
