# Fuzz targets of the input readers (issue 14): one LLVMFuzzerTestOneInput per reader, each with
# its seeds (the shipped files it reads) and the committed inputs of tests/fuzz/corpus/<target>/
# (hand-made seeds where nothing is shipped, and every input a fuzzer found a bug with).
#   RITSTAR_FUZZ=ON (scripts/ci/fuzz.sh, clang): fuzz_<target>, libFuzzer programs under ASan and UBSan.
#   otherwise, with the tests: replay_<target>, the same target under a plain main
#   (replay_main.cpp), run by ctest on the seeds and the committed inputs in every pass.
set(RITSTAR_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(RITSTAR_SHIPPED ${PROJECT_SOURCE_DIR}/experiments)

# ritstar_fuzz_target(<name> LINK <libraries>... [SOURCES <extra sources>...] [DICT <file>] [SEEDS <dirs>...])
#   DICT: a libFuzzer dictionary (tokens the mutations insert: keys, tags, extreme numbers).
function(ritstar_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "DICT" "LINK;SOURCES;SEEDS")
  set(seeds ${arg_SEEDS})
  if(EXISTS ${RITSTAR_FUZZ_CORPUS}/${name})
    list(APPEND seeds ${RITSTAR_FUZZ_CORPUS}/${name})
  endif()
  if(RITSTAR_FUZZ)
    set(program fuzz_${name})
    add_executable(${program} fuzz_${name}.cpp ${arg_SOURCES})
    target_link_options(${program} PRIVATE -fsanitize=fuzzer)
    add_dependencies(ritstar_fuzzers ${program})
    # scripts/ci/fuzz.sh reads one line per target: name, program, dictionary, seed directories.
    list(JOIN seeds " " seed_list)
    file(APPEND ${RITSTAR_FUZZ_LIST} "${name} $<TARGET_FILE:${program}> ${CMAKE_CURRENT_SOURCE_DIR}/${arg_DICT} ${seed_list}\n")
  else()
    set(program replay_${name})
    add_executable(${program} fuzz_${name}.cpp ${arg_SOURCES} replay_main.cpp)
    add_test(NAME Fuzz.${name}.CorpusReplays COMMAND ${program} ${seeds})
    # The suppressions matter in the sanitizer pass only (a leak inside urdfdom, see lsan.supp).
    set_tests_properties(Fuzz.${name}.CorpusReplays PROPERTIES TIMEOUT 120
                         ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  endif()
  target_link_libraries(${program} PRIVATE ${arg_LINK})
  target_compile_definitions(${program} PRIVATE RITSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

if(RITSTAR_FUZZ)
  add_custom_target(ritstar_fuzzers)
  set(RITSTAR_FUZZ_LIST ${CMAKE_BINARY_DIR}/fuzz_targets.txt.in)
  file(WRITE ${RITSTAR_FUZZ_LIST} "")
endif()

ritstar_fuzz_target(scene LINK ritstar_scenes DICT yaml.dict SEEDS ${RITSTAR_SHIPPED}/environments)
# The config loader lives in the app's library, which links the planners; it needs only the scenes
# wing, so the fuzz build compiles its one source file instead of the app.
ritstar_fuzz_target(campaign_config LINK ritstar_scenes SOURCES ${RITSTAR_SHIPPED}/app/campaign.cpp DICT yaml.dict
                    SEEDS ${RITSTAR_SHIPPED}/configs)
ritstar_fuzz_target(urdf LINK ritstar_geometry DICT urdf.dict SEEDS ${RITSTAR_SHIPPED}/robots)
# No mesh files are shipped: the seeds are tests/fuzz/corpus/obj/ and stl/.
ritstar_fuzz_target(obj LINK ritstar_geometry DICT mesh.dict)
ritstar_fuzz_target(stl LINK ritstar_geometry DICT mesh.dict)

if(RITSTAR_FUZZ)
  # $<TARGET_FILE> is known at generation time only.
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/fuzz_targets.txt INPUT ${RITSTAR_FUZZ_LIST})
endif()
