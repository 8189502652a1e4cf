#pragma once
// Memory policy for rendering processes (glibc on Linux). lavapipe keeps its images and buffers
// in malloc'd memory, and a single-frame render touches tens of megabytes of it for the first
// time (a 1024x1024 4x MSAA colour and depth target alone is 32 MiB): on this kind of virtual
// machine every first touch of a 4 KiB page is a costly fault. One malloc arena for all threads
// and a heap region the kernel may back with 2 MiB transparent huge pages take most of those
// faults away (the figures: docs/performance.md, measured by bench/render_vs_f3d.py).

namespace orbit::render {

/// Sets glibc's malloc to one arena (memory freed by the loading thread serves the driver),
/// serves allocations up to 32 MiB from the heap and keeps freed heap. Does nothing where that
/// is not available. Call once, first thing in main.
void tuneHeapForRendering();

/// Marks a 256 MiB stretch at the heap's top MADV_HUGEPAGE (address space only: nothing is
/// touched, so the resident size does not grow yet), for a process that renders one picture:
/// `orbit render`. Not for sequences: the heap's top creeps up over hundreds of frames, and in
/// 2 MiB pages each step shows as 2 MiB more resident (a 1,000-frame turntable grew 4 to 6 MiB
/// with it, under 1 MiB without; tests/gpu/soak_test.cpp). Call before the scene's meshes load.
void backHeapWithHugePages();

}  // namespace orbit::render
