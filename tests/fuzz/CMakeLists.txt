# Parser fuzzing (tests/support/fuzz.hpp): every parser of an input file against mutated inputs.
# The default suite runs 20,000 inputs per parser; the long label runs 10^6 of each (one test per
# parser so they spread over the cores), and so does the asan preset's long run (docs/testing.md).
find_package(ZLIB REQUIRED)
mpyr_add_test(fuzz_parsers_fuzz_test SOURCES parsers_fuzz_test.cpp
              LIBS mpyr_pyramid mpyr_rl mpyr_humanoid mpyr_engine mpyr_nn ZLIB::ZLIB)
foreach(parser Mjcf Bvh Npy AmassNpz MotionSet Checkpoint Trajectory PpoConfig DistillConfig RetargetConfig)
  add_test(NAME fuzz_parsers_million_${parser}
           COMMAND fuzz_parsers_fuzz_test --gtest_filter=ParserFuzz.${parser})
  set_tests_properties(fuzz_parsers_million_${parser} PROPERTIES
                       LABELS long ENVIRONMENT "MPYR_FUZZ_INPUTS=1000000" TIMEOUT 7200)
endforeach()
