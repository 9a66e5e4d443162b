#ifndef MOCOMP_OFFLINE_TRACKING_REPLAY_H_
#define MOCOMP_OFFLINE_TRACKING_REPLAY_H_

#include <cstddef>
#include <functional>

#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/tracking_estimate.h"
#include "mocomp/core/tracking_session.h"

namespace mocomp {

// Replays a session in time order (IMU by sample time, OTS frames by receive time) through the
// chosen estimator. Not real-time code: it allocates the whole trajectory.
TrackingEstimate ReplayTracking(const TrackingSession& session, TrackingMode mode);

// The same replay, its estimate handed over in pieces of at most `piece_rows` rows (> 0) as it is
// produced, so that a caller can write an hour at 500 Hz while the filter runs instead of holding
// it (0.9 GB with the covariances). Each piece holds the NIS of the frames fused during it and the
// counters so far; `take` may move the piece's contents away, the replay clears it after the call.
// Pieces without rows are not handed over. Returns the final counters. The concatenated pieces are
// the estimate of the overload above.
OtsImuEkfCounters ReplayTracking(const TrackingSession& session, TrackingMode mode,
                                 size_t piece_rows,
                                 const std::function<void(TrackingEstimate& piece)>& take);

// That replay as a source of pieces, for io::WriteEstimateFiles. `session` must outlive it.
EstimatePieceSource ReplayInPieces(const TrackingSession& session, TrackingMode mode);

}  // namespace mocomp

#endif  // MOCOMP_OFFLINE_TRACKING_REPLAY_H_
