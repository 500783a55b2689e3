// PD gains for tracking motion with the SMPL humanoid. The MJCF's hinge `user` values carry PHC's
// per-joint gains, but PHC's own humanoid generator drives the simulated humanoid with gains about
// four times stiffer. Measured here (tests/humanoid/pd_tracking_long_test.cpp, root held on its
// reference): with the MJCF's gains body-position errors reach 7.8 cm and 5 of the 10 bundled
// clips miss 5 cm; with twice the gains one clip misses (6.3 cm); with four times every clip
// passes (<= 1.1 deg, <= 3.5 cm). Tracking uses engine::StepConfig::gain_scale = this value; the
// engine's stability scenario keeps the MJCF's gains (and is also tested at four times).
#pragma once

namespace mpyr::humanoid {

inline constexpr double kTrackingGainScale = 4.0;

}  // namespace mpyr::humanoid
