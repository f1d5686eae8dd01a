# An outside project that plans with RIT* through OMPL's API, using only an installed ritstar
# (README.md, "RIT* from OMPL"; built and run in CI by scripts/ci/omplplanner.sh).
cmake_minimum_required(VERSION 3.16)
project(ritstar_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ritstar 0.1 REQUIRED)
add_executable(plan_with_ritstar plan_with_ritstar.cpp)
target_link_libraries(plan_with_ritstar PRIVATE ritstar::ompl)
