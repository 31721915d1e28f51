# chutesim_module(NAME [INSTALLED] PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Builds src/NAME/*.cpp into the static library chutesim_NAME. Headers are included as "NAME/file.h",
# the public ones of include/ as "chutesim/...". An INSTALLED module is one the CMake package exports
# (chutesim::NAME, cmake/chutesimConfig.cmake.in): its users see include/ alone, never src/, which
# holds its private headers.
function(chutesim_module name)
  cmake_parse_arguments(M "INSTALLED" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(chutesim_${name} STATIC ${srcs})
    if(M_INSTALLED)
      target_include_directories(chutesim_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                 $<BUILD_INTERFACE:${CHUTESIM_GENERATED_INCLUDE_DIR}>
                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE ${PROJECT_SOURCE_DIR}/src)
      set_target_properties(chutesim_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME chutesim_${name})
      add_library(chutesim::${name} ALIAS chutesim_${name})
    else()
      target_include_directories(chutesim_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include
                                 ${CHUTESIM_GENERATED_INCLUDE_DIR})
    endif()
    target_link_libraries(chutesim_${name} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  else()
    # A header-only module (or one being started) is an interface library with the same graph.
    add_library(chutesim_${name} INTERFACE)
    target_include_directories(chutesim_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include
                               ${CHUTESIM_GENERATED_INCLUDE_DIR})
    target_link_libraries(chutesim_${name} INTERFACE ${M_PUBLIC_DEPS} ${M_PRIVATE_DEPS})
  endif()
endfunction()

# chutesim_test(MODULE LIBS ...): one doctest executable per module from tests/MODULE/*.cpp,
# sharing the strict test main, registered with ctest.
function(chutesim_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${name}/*.cpp)
  add_executable(test_${name} ${srcs} ${PROJECT_SOURCE_DIR}/tests/test_main.cpp)
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(test_${name} PRIVATE ${T_LIBS})
  target_compile_definitions(test_${name} PRIVATE CHUTESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(CHUTESIM_SANITIZE)
    target_compile_definitions(test_${name} PRIVATE CHUTESIM_SANITIZED=1)  # tests/test_budget.h
  endif()
  add_test(NAME ${name} COMMAND test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
