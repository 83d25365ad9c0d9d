# The two checking builds of issue 14 (tests/fuzz/README.md says how to run them):
#   OMNI3D_SANITIZE: AddressSanitizer (leak checks included) and UndefinedBehaviorSanitizer on
#     every target, halting on the first report (scripts/sanitize.sh, build-asan/).
#   OMNI3D_FUZZ: clang's libFuzzer; libraries get coverage instrumentation and both sanitizers,
#     and tests/fuzz builds the fuzzing executable (scripts/fuzz.sh, build-fuzz/).
set(OMNI3D_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                           -fno-omit-frame-pointer)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC leaves this out of -fsanitize=undefined; clang includes it (issue 16 item 5 is one).
  list(APPEND OMNI3D_SANITIZER_FLAGS -fsanitize=float-cast-overflow)
endif()

if(OMNI3D_SANITIZE OR OMNI3D_FUZZ)
  add_link_options(${OMNI3D_SANITIZER_FLAGS})
  # Under ASan, Eigen stops assuming that glibc's malloc is 16-byte aligned and uses its own
  # aligned allocator, while Debian's (uninstrumented) Ceres still assumes it: memory allocated
  # on one side and freed on the other was a bad-free in Eigen::BDCSVD (issue 16's note).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(OMNI3D_SANITIZE)
  add_compile_options(${OMNI3D_SANITIZER_FLAGS})
endif()
if(OMNI3D_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OMNI3D_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link ${OMNI3D_SANITIZER_FLAGS}
                      -Wno-unknown-warning-option)
endif()
