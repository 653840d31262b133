#include "analysis/heap.hpp"

#include <malloc.h>

namespace mocapkf::analysis {

void keep_clip_buffers_in_heap() {
  mallopt(M_MMAP_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

}  // namespace mocapkf::analysis
