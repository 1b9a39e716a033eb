# libovoid: the kernel (stores, schedule, plugin loading, run files, geometry).
file(GLOB_RECURSE OVOID_KERNEL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(FILTER OVOID_KERNEL_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(ovoid_kernel SHARED ${OVOID_KERNEL_SOURCES})
set_target_properties(ovoid_kernel PROPERTIES OUTPUT_NAME ovoid EXPORT_NAME ovoid
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(ovoid_kernel
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ovoid_kernel
  PUBLIC Boost::headers spdlog::spdlog
  PRIVATE Boost::filesystem Boost::program_options Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(ovoid_kernel PRIVATE
  OVOID_VERSION="${PROJECT_VERSION}"
  OVOID_PLUGIN_SUBDIR="${OVOID_PLUGIN_SUBDIR}")
add_library(ovoid::ovoid ALIAS ovoid_kernel)

file(GLOB OVOID_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp")
add_executable(ovoid_cli ${OVOID_CLI_SOURCES})
set_target_properties(ovoid_cli PROPERTIES OUTPUT_NAME ovoid)
target_include_directories(ovoid_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(ovoid_cli PRIVATE OVOID_VERSION="${PROJECT_VERSION}")
target_link_libraries(ovoid_cli PRIVATE ovoid_kernel Boost::filesystem Boost::program_options nlohmann_json::nlohmann_json
                      OpenMP::OpenMP_CXX)
# bin/ovoid finds lib/libovoid.so in the build tree and in an install, by
# the same RUNPATH: one that CMake would rewrite at install it pads with ':'
# in the build tree, and an empty entry means the current folder.
set_target_properties(ovoid_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}"
                      BUILD_WITH_INSTALL_RPATH ON)

install(TARGETS ovoid_kernel EXPORT ovoidTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ovoid_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ovoid DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Several ranks under mpirun (parallel/ranks): MPI with OVOID_MPI, else one rank.
if(OVOID_MPI)
  target_link_libraries(ovoid_kernel PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ovoid_kernel PRIVATE OVOID_HAVE_MPI=1)
  # libmpi is on the loader's path; a build RPATH to MPI's folder would come
  # padded with an empty entry, the current folder (as for the plugins).
  set_target_properties(ovoid_kernel PROPERTIES SKIP_BUILD_RPATH ON)
endif()
