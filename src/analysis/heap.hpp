#pragma once
// Process-wide malloc settings for programs that analyse many clips (the CLI, the benchmarks).

namespace mocapkf::analysis {

// Clip-sized buffers (a few MB each, several per clip) would otherwise each be a fresh mmap
// whose pages the kernel faults in and zeroes on first touch: for a library that costs more
// system time than parsing. Keeping them in the heap lets freed buffers be reused as they are.
// Call once, at the start of main, before other threads exist.
void keep_clip_buffers_in_heap();

}  // namespace mocapkf::analysis
