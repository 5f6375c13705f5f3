//! The second core, used the same way everywhere: large per-item loops run
//! on all threads, with results — and the first error — exactly as the
//! serial loop would give them, whatever the thread count.

use rayon::prelude::*;

/// Below this many items a loop runs on the calling thread only: for small
/// solids, waking the other threads costs more than it saves.
pub const PAR_MIN: usize = 4096;

/// `f(0), …, f(n − 1)` in order, computed on all threads when `n` reaches
/// [`PAR_MIN`]. On failure the error is the one of the smallest failing
/// index, as the serial loop would report, whatever the thread count.
pub fn map_in_order<T, E, F>(n: usize, f: F) -> Result<Vec<T>, E>
where
    T: Send,
    E: Send,
    F: Fn(usize) -> Result<T, E> + Sync + Send,
{
    if n < PAR_MIN {
        return (0..n).map(f).collect();
    }
    // an indexed collect allocates the result once, at its final size
    let out: Vec<Option<T>> = (0..n).into_par_iter().map(|i| f(i).ok()).collect();
    // `map_while` collects in place (the same allocation), where `flatten`
    // would copy into a new one; it stops at the first `None`
    let out: Vec<T> = out.into_iter().map_while(|x| x).collect();
    if out.len() == n {
        return Ok(out);
    }
    drop(out);
    if let Some(e) = (0..n).into_par_iter().find_map_first(|i| f(i).err()) {
        return Err(e);
    }
    // f failed once and not again: recompute serially, in order
    (0..n).map(f).collect()
}

/// `f` run on a pool of exactly `threads` threads (tests use it to show that
/// results do not depend on the thread count).
pub fn with_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
        .install(f)
}
