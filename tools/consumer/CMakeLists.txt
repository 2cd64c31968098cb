# A consumer of the installed dexrot package: nothing of dexrot's tree is used
# but what `cmake --install` put under the prefix (tools/consumer/check.sh).
cmake_minimum_required(VERSION 3.22)
project(dexrot_consumer LANGUAGES CXX)
find_package(dexrot 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE dexrot::core)
