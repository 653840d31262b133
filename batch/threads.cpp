#include "batch/threads.hpp"

#include <oneapi/tbb/info.h>

namespace mocapkf::batch {

int resolve_threads(int requested) {
  return requested > 0 ? requested : static_cast<int>(oneapi::tbb::info::default_concurrency());
}

}  // namespace mocapkf::batch
