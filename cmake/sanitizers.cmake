# The checking build of issue 14 (tests/fuzz/README.md says how to run it):
#   OMNI3D_SANITIZE: AddressSanitizer (leak checks included) and UndefinedBehaviorSanitizer on
#     every target, halting on the first report.
#   OMNI3D_FUZZ (clang only; implies OMNI3D_SANITIZE): libFuzzer's coverage instrumentation on
#     every target too, and tests/fuzz builds the fuzzing executable omni3d_fuzz.
#   OMNI3D_TSAN: ThreadSanitizer on every target (not with OMNI3D_SANITIZE: TSan excludes ASan);
#     scripts/tsan.sh builds the threaded tests with it in build-tsan/.
# scripts/sanitize.sh and scripts/fuzz.sh share one such build in build-asan/ (clang, both on), so
# CI compiles the libraries with the sanitizers once for the tests and the fuzzer alike.
if(OMNI3D_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OMNI3D_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(OMNI3D_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(OMNI3D_SANITIZE)
  set(sanitizer_flags -fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC leaves this out of -fsanitize=undefined; clang includes it (issue 16 item 5 is one).
    list(APPEND sanitizer_flags -fsanitize=float-cast-overflow)
  endif()
  add_compile_options(${sanitizer_flags})
  add_link_options(${sanitizer_flags})
  # Under ASan, Eigen stops assuming that glibc's malloc is 16-byte aligned and uses its own
  # aligned allocator, while Debian's (uninstrumented) Ceres still assumes it: memory allocated
  # on one side and freed on the other was a bad-free in Eigen::BDCSVD (issue 16's note).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(OMNI3D_TSAN)
  if(OMNI3D_SANITIZE)
    message(FATAL_ERROR "OMNI3D_TSAN and OMNI3D_SANITIZE exclude each other")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_compile_options(-Wno-unknown-warning-option)  # the GCC-only -Wshadow=local
endif()
