# dexrot::core - the exact library. Header-only templates over the field type;
# linking it brings GMP (mpq_rational) and Boost.Multiprecision.
add_library(dexrot_core INTERFACE)
add_library(dexrot::core ALIAS dexrot_core)
target_include_directories(dexrot_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(dexrot_core INTERFACE cxx_std_20)
target_link_libraries(dexrot_core INTERFACE Boost::headers PkgConfig::DEXROT_GMP)

include(GNUInstallDirs)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS dexrot_core EXPORT dexrotTargets)
install(EXPORT dexrotTargets NAMESPACE dexrot:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dexrot)
