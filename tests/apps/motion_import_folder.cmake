# `mpyr motion import DIR --recursive` on a generated AMASS-like folder (amass_folder_fixture.hpp):
# three clips import with '/'-separated relative names and resampled frame counts, the four bad
# files are skipped, listed on stderr and in SET.skipped.tsv, the betas/gender note comes once, and
# one and two threads write the same file. A folder without --recursive is a usage error (exit 2);
# a folder with nothing importable exits 1 and writes no set.
# cmake -DMPYR=<mpyr> -DWRITER=<humanoid_amass_folder_writer> -DWORK=<scratch dir> -P motion_import_folder.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${WRITER} ${WORK}/amass RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${WRITER} ${WORK}/amass: exit ${status}")
endif()

# WORK as a regular expression that matches only itself
string(REGEX REPLACE "([][+.*()^$?|\\{}])" "\\\\\\1" work_regex "${WORK}")

# mpyr ARGS...: exit status, stdout and stderr in last_status, last_output, last_error.
function(mpyr)
  execute_process(COMMAND ${MPYR} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(last_status "${status}" PARENT_SCOPE)
  set(last_output "${out}" PARENT_SCOPE)
  set(last_error "${err}" PARENT_SCOPE)
endfunction()

set(note "betas and gender ignored: clips are retargeted onto the bundled SMPL humanoid's body")
set(skipped_files ACCAD/Male1/bad_zip.npz CMU/02/empty_poses.npz CMU/02/no_poses.npz CMU/02/wide_poses.npz)
set(skipped_reasons "end-of-central-directory" "expected 1 to 10000000 frames, found 0"
                    "expected an array 'poses'" "found \\(10, 99\\)")

foreach(threads 1 2)
  mpyr(motion import ${WORK}/amass --recursive --threads ${threads} --out ${WORK}/t${threads}.motionset)
  if(NOT last_status EQUAL 0 OR NOT last_output MATCHES "clips 3\nskipped 4\nframes 45\n")
    message(FATAL_ERROR "import at ${threads} threads: exit ${last_status}\n${last_output}\n${last_error}")
  endif()
  string(REGEX MATCHALL "${note}" notes "${last_error}")
  list(LENGTH notes note_count)
  if(NOT note_count EQUAL 1)
    message(FATAL_ERROR "expected the betas/gender note once on stderr, found it ${note_count} times:\n${last_error}")
  endif()
  if(NOT last_error MATCHES "skipped 4 of 7 files \\(listed in ${work_regex}/t${threads}.motionset.skipped.tsv\\)")
    message(FATAL_ERROR "no skipped-file summary on stderr:\n${last_error}")
  endif()
  # path<TAB>reason per skipped file, in sorted order; the reason repeats the path
  file(STRINGS ${WORK}/t${threads}.motionset.skipped.tsv lines)
  list(LENGTH lines line_count)
  if(NOT line_count EQUAL 4)
    message(FATAL_ERROR "expected 4 lines in the skipped list, found ${line_count}: ${lines}")
  endif()
  foreach(i RANGE 3)
    list(GET lines ${i} line)
    list(GET skipped_files ${i} file)
    list(GET skipped_reasons ${i} reason)
    set(path ${WORK}/amass/${file})
    set(path_regex ${work_regex}/amass/${file})
    if(NOT line MATCHES "^${path_regex}\t${path_regex}: .*${reason}")
      message(FATAL_ERROR "skipped-list line ${i}: expected ${path}, a tab and '${reason}', found: ${line}")
    endif()
    if(NOT last_error MATCHES "\n  ${path_regex}: [^\n]*${reason}")
      message(FATAL_ERROR "stderr does not list ${path} with '${reason}':\n${last_error}")
    endif()
  endforeach()
endforeach()
file(SHA256 ${WORK}/t1.motionset one)
file(SHA256 ${WORK}/t2.motionset two)
if(NOT one STREQUAL two)
  message(FATAL_ERROR "the motion set written at 1 thread differs from the one at 2 threads")
endif()

# names and frame counts as motion stats reads them back
mpyr(motion stats ${WORK}/t1.motionset --json)
if(NOT last_status EQUAL 0)
  message(FATAL_ERROR "motion stats: exit ${last_status}\n${last_error}")
endif()
string(JSON clip_count LENGTH "${last_output}" clips)
if(NOT clip_count EQUAL 3)
  message(FATAL_ERROR "motion stats lists ${clip_count} clips, not 3:\n${last_output}")
endif()
set(names ACCAD/Male1/Walk_poses CMU/01/01_01_poses CMU/01/01_02_poses)
set(frames 13 16 16)  # 0.4 s at 120 Hz, 0.5 s at 60 Hz (SMPL, 72) and at 50 Hz, resampled to 30 Hz
foreach(i RANGE 2)
  string(JSON name GET "${last_output}" clips ${i} name)
  string(JSON count GET "${last_output}" clips ${i} frames)
  list(GET names ${i} expected_name)
  list(GET frames ${i} expected_frames)
  if(NOT name STREQUAL expected_name OR NOT count EQUAL expected_frames)
    message(FATAL_ERROR "clip ${i}: expected ${expected_name} with ${expected_frames} frames, found ${name} with ${count}")
  endif()
endforeach()

# A folder without --recursive is refused before anything is read.
mpyr(motion import ${WORK}/amass --out ${WORK}/plain.motionset)
if(NOT last_status EQUAL 2 OR NOT last_error MATCHES "is a directory; add --recursive" OR EXISTS ${WORK}/plain.motionset)
  message(FATAL_ERROR "a folder without --recursive: exit ${last_status}\n${last_error}")
endif()

# Nothing importable: exit 1, no set, the list still written.
mpyr(motion import ${WORK}/amass/CMU/02 --recursive --threads 2 --out ${WORK}/none.motionset)
if(NOT last_status EQUAL 1 OR NOT last_error MATCHES "no clip imported: all 3 files were skipped" OR EXISTS ${WORK}/none.motionset
   OR NOT EXISTS ${WORK}/none.motionset.skipped.tsv)
  message(FATAL_ERROR "a folder of bad files: exit ${last_status}\n${last_error}")
endif()

# Only good files without betas/gender: no note, and the stale skipped list of the earlier run goes.
mpyr(motion import ${WORK}/amass/CMU/01 --recursive --out ${WORK}/t1.motionset)
if(NOT last_status EQUAL 0 OR NOT last_output MATCHES "clips 2\nskipped 0\n" OR last_error MATCHES "betas and gender"
   OR EXISTS ${WORK}/t1.motionset.skipped.tsv)
  message(FATAL_ERROR "a folder of good SMPL files: exit ${last_status}\n${last_output}\n${last_error}")
endif()
message(STATUS "motion import --recursive: 3 clips imported, 4 files skipped and listed, same set at 1 and 2 threads")
