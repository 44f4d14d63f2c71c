#pragma once
// The image libraries' thread pools under the process's thread budget
// (`--threads N`, vfd/core/utilities/thread_limit.hpp). OpenCV runs its
// parallel loops (resizing, filtering, painterly's stroke passes) on a pool
// sized to the cores unless told otherwise; OpenImageIO and OpenEXR are
// capped by image_io.cpp before each TIFF or EXR file, from threadLimit().
namespace vfd {

/// Caps OpenCV's parallel loops at n threads, the calling thread included
/// (n = 1: they run on the caller, no pool is started); n <= 0 restores
/// OpenCV's default (all cores). Call it before the first image operation;
/// the CLI calls it with `--threads`.
void limitImageThreads(int n);

}  // namespace vfd
