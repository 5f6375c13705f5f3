//! Memory-access helpers for the searches over big graphs with scattered
//! node numbers.

/// Hints the processor to start loading `x` into the cache (no effect on
/// other targets). Only used where the next reads are known but scattered.
#[inline(always)]
pub(crate) fn prefetch<T>(x: &T) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
        // SAFETY: prefetching is a hint without memory effects; `x` is a
        // valid reference anyway.
        #[allow(unused_unsafe)]
        unsafe {
            _mm_prefetch::<_MM_HINT_T0>((x as *const T).cast::<i8>());
        };
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = x;
}
