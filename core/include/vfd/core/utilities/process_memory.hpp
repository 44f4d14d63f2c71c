#pragma once
// Process-wide allocator settings for programs built on vfd (the CLI, the
// studio, the benchmarks). Libraries never call this.

namespace vfd {

/// Asks glibc's malloc to keep freed large blocks for reuse instead of giving
/// them back to the kernel: blocks up to 32 MB come from the heap rather than
/// their own mmap, and up to 256 MB of free heap top stays mapped. Editing and
/// analysis allocate many mesh-sized arrays per operation (face masks, field
/// copies); with glibc's defaults each of them is a fresh mapping whose pages
/// fault on first touch, a cost that grows with the mesh and has nothing to
/// do with the work done. Call once at program start. No-op without glibc.
void keepFreedMemoryForReuse();

}  // namespace vfd
