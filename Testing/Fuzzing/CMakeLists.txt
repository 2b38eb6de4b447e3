# Fuzz targets of the toolkit's parsers (ArticulateFuzzing.h). Two builds:
# - ARTICULATE_FUZZING=ON (clang; Utilities/fuzz.sh configures it): every
#   target is a libFuzzer program, the toolkit compiled with coverage,
#   AddressSanitizer and UndefinedBehaviorSanitizer (top CMakeLists.txt);
# - otherwise each target replays its corpus folder (seeds and the crashes
#   once found) as a ctest test, so the regressions run everywhere.
# Each target and the modules it reads with (joined by +).
set(articulate_fuzz_targets
  SegmentFiles Core
  CorpusFiles Core+Acquisition+Simulation
  TableFiles Core+Model
  CollectionFiles Core
  FlowFiles Registration
  RawScanFiles Acquisition
  PNGFiles Core)

set(articulate_fuzzers)
list(LENGTH articulate_fuzz_targets count)
math(EXPR last "${count} - 1")
foreach (i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET articulate_fuzz_targets ${i} name)
  list(GET articulate_fuzz_targets ${j} modules)
  string(REPLACE "+" ";" modules "${modules}")
  set(libraries)
  foreach (module IN LISTS modules)
    list(APPEND libraries "Articulate::${module}")
  endforeach ()
  set(target "ArticulateFuzz${name}")
  if (ARTICULATE_FUZZING)
    add_executable(${target} "Fuzz${name}.cxx")
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else ()
    add_executable(${target} "Fuzz${name}.cxx" FuzzReplay.cxx)
    add_test(NAME "Fuzz-${name}-Regressions"
      COMMAND ${target} "${CMAKE_CURRENT_SOURCE_DIR}/Corpus/${name}")
  endif ()
  target_link_libraries(${target} PRIVATE ${libraries} VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
  list(APPEND articulate_fuzzers ${target})
endforeach ()
# `ninja fuzzers` builds them all (and only what they need).
add_custom_target(fuzzers DEPENDS ${articulate_fuzzers})
