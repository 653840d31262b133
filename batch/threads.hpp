#pragma once
// The one place "0 threads" means "all cores".

namespace mocapkf::batch {

// The worker threads a run uses: `requested`, or oneTBB's default concurrency when it is 0.
int resolve_threads(int requested);

}  // namespace mocapkf::batch
