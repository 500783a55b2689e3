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
# Fused multiply-add contraction is allowed: every lane runs the same instructions, so results
# stay identical across batch sizes and thread counts. No -ffast-math: NaN checks must work.
target_compile_options(mpyr_options INTERFACE -ffp-contract=fast)
if(MPYR_SANITIZE)
  target_compile_options(mpyr_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(mpyr_options INTERFACE -fsanitize=address,undefined)
endif()
