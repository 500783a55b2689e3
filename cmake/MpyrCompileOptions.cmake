# Compiler flags shared by every MotionPyramid target (through the mpyr_options interface target).
add_library(mpyr_options INTERFACE)
target_compile_options(mpyr_options INTERFACE -Wall -Wextra -Wno-psabi)
target_include_directories(mpyr_options INTERFACE ${PROJECT_SOURCE_DIR})
if(MPYR_WERROR)
  target_compile_options(mpyr_options INTERFACE -Werror)
endif()
if(MPYR_NATIVE)
  target_compile_options(mpyr_options INTERFACE -march=native)
endif()
if(MPYR_PORTABLE)
  # One instruction set and no contraction: the same source gives the same operations whatever the
  # build machine, and nn/ knows to pin its GEMM (MPYR_PORTABLE).
  target_compile_options(mpyr_options INTERFACE -march=x86-64-v4 -mtune=generic -ffp-contract=off)
  target_compile_definitions(mpyr_options INTERFACE MPYR_PORTABLE=1)
else()
  # Fused multiply-add contraction is allowed: every lane runs the same instructions, so results
  # stay identical across batch sizes and thread counts (on one machine kind). No -ffast-math:
  # NaN checks must work.
  target_compile_options(mpyr_options INTERFACE -ffp-contract=fast)
endif()
if(MPYR_SANITIZE)
  target_compile_options(mpyr_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(mpyr_options INTERFACE -fsanitize=address,undefined)
endif()
