# dexrot_claims: the one place generators and claim checks live. Properties,
# `dexrot verify`, the corpus regenerator and the fuzz harnesses all use it.
add_library(dexrot_claims STATIC
  src/generators.cpp src/shrink.cpp src/claim_kit.cpp src/claims.cpp
  src/claims_lemmas.cpp src/claims_blocking.cpp src/claims_robust.cpp src/claims_polygon.cpp src/claims_gait.cpp
  src/claims_friction.cpp)
add_library(dexrot::claims ALIAS dexrot_claims)
target_include_directories(dexrot_claims PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dexrot_claims PUBLIC dexrot::core dexrot::io CGAL::CGAL PkgConfig::DEXROT_MPFR PkgConfig::DEXROT_GMP)
