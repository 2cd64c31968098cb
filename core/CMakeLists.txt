# dexrot::core - the exact library. Header-only templates over the field type;
# linking it brings GMP (mpq_rational) and Boost.Multiprecision.
add_library(dexrot_core INTERFACE)
add_library(dexrot::core ALIAS dexrot_core)
set_target_properties(dexrot_core PROPERTIES EXPORT_NAME core)  # installed as dexrot::core too
target_include_directories(dexrot_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(dexrot_core INTERFACE cxx_std_20)
target_link_libraries(dexrot_core INTERFACE Boost::headers PkgConfig::DEXROT_GMP)

include(GNUInstallDirs)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS dexrot_core EXPORT dexrotTargets)
install(EXPORT dexrotTargets NAMESPACE dexrot:: FILE dexrotTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dexrot)
# find_package(dexrot): the package config with its version file.
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/dexrotConfig.cmake.in
  ${PROJECT_BINARY_DIR}/dexrotConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dexrot)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dexrotConfigVersion.cmake COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/dexrotConfig.cmake ${PROJECT_BINARY_DIR}/dexrotConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dexrot)
