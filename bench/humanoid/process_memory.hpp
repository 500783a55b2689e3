// Resident memory of this process from /proc/self/status, for the motion-library benchmarks:
// current (VmRSS) and peak (VmHWM) bytes, and a reset of the peak (Linux clear_refs 5), so that
// the peak of one operation can be read as peak_bytes() after reset_peak(). 0 where unreadable.
#pragma once

#include <cstddef>

namespace mpyr::bench {

std::size_t resident_bytes();
std::size_t peak_resident_bytes();
// Returns false where the kernel refuses (the peak then covers the whole process so far).
bool reset_peak_resident();

}  // namespace mpyr::bench
