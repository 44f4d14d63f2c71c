#pragma once
// The image libraries' thread pools under the process's thread budget
// (`--threads N`, vfd/core/utilities/thread_limit.hpp). OpenCV runs its
// parallel loops (vfd::resize here) on a pool sized to the cores unless told
// otherwise: resize() sets it from threadLimit() before each call.
// OpenImageIO and OpenEXR are capped by image_io.cpp before each TIFF or EXR
// file, from threadLimit(). (Painterly's loops run on its own workers, and the
// OpenCV filters of its paper reference are sized by the caller.)
namespace vfd {

/// Caps OpenCV's parallel loops at n threads, the calling thread included
/// (n = 1: they run on the caller, no pool is started); n <= 0 restores
/// OpenCV's default (all cores). Cheap when n has not changed since the last
/// call.
void limitImageThreads(int n);

}  // namespace vfd
